// capillary/grid/mac_velocity.h — the staggered (MAC) velocity on sparse OpenVDB trees.
//
//   MacVelocity u = MacVelocity::create(geometry, bandMask);
//   MacSampler s(u, geometry, WallGhost::FreeSlip);   // one per thread
//   openvdb::Vec3d v = s.velocity(geometry.worldToIndex(x));
//
// Component a is a FloatGrid whose voxel (i,j,k) holds u_a on the face at index
// position ijk − ½e_a (see grid_geometry.h). All three share the band's topology.
// Sampling is trilinear in each component's own lattice, which is exact for the
// piecewise-trilinear field that the particle↔grid transfers assume.
//
// At the domain walls. A component's samples across a wall (u_x beside the floor y = 0)
// end at cell centres, half a voxel inside; in the half voxel between them and the wall,
// and beyond it (a Runge–Kutta stage point), the sampler continues the field by the
// wall's ghost rather than reading the missing lattice point outside as 0:
//   FreeSlip: even mirror, u(−s) = u(s): constant, no normal gradient (zero shear stress);
//   NoSlip:   odd mirror,  u(−s) = −u(s): linear to zero on the wall.
// A zero ghost would drag the particles within half a voxel of a free-slip wall; with the
// even ghost a slab sliding at 0.1 m/s along a floor or ceiling keeps 0.1 m/s there
// (tests/physics/test_wall_slip.cpp asserts it to 1e-5). The component normal to a wall
// needs none: its samples lie on the wall.
#pragma once

#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>

#include <array>

namespace capillary {

struct MacVelocity {
    std::array<openvdb::FloatGrid::Ptr, 3> comp;

    static MacVelocity create(const GridGeometry& g, const openvdb::MaskGrid& band);
    MacVelocity deepCopy() const;
};

// How a velocity component continues past its last samples at the domain walls (above).
enum class WallGhost { FreeSlip, NoSlip };

// Trilinear weight of a lattice point at offset d (index units).
inline double hat(double d) { return std::max(0.0, 1.0 - std::abs(d)); }

class MacSampler {
public:
    MacSampler(const MacVelocity& u, const GridGeometry& g, WallGhost walls)
        : acc_{u.comp[0]->getConstAccessor(), u.comp[1]->getConstAccessor(),
               u.comp[2]->getConstAccessor()},
          cells_(g.cells()),
          walls_(walls) {}

    // Component a at index-space position s; if grad != nullptr, also ∇u_a in index
    // units (divide by dx for world units).
    double component(int a, const openvdb::Vec3d& s, openvdb::Vec3d* grad = nullptr) const {
        openvdb::Vec3d q = s;
        // Across each wall the ghost scales the last samples' value by `ghost` (1 for
        // free slip; 1 − 2r for no slip, r the distance beyond them, 0 on the wall).
        double ghost[3] = {1, 1, 1}, slope[3] = {0, 0, 0};
        bool beyond[3] = {false, false, false};
        for (int b = 0; b < 3; ++b) {
            if (b == a) continue;
            const double last = cells_[b] - 1;
            if (q[b] >= 0 && q[b] < last) continue;  // between samples
            const double r = q[b] < 0 ? -q[b] : q[b] - last;
            beyond[b] = true;
            const double outward = q[b] < 0 ? -1 : 1;
            q[b] = q[b] < 0 ? 0 : last;
            if (walls_ == WallGhost::NoSlip) {
                ghost[b] = std::max(0.0, 1 - 2 * r);
                slope[b] = ghost[b] > 0 ? -2 * outward : 0;
            }
        }
        q[a] += 0.5;  // into the lattice of component a
        const openvdb::Coord b(int(std::floor(q[0])), int(std::floor(q[1])), int(std::floor(q[2])));
        const openvdb::Vec3d t = q - b.asVec3d();  // in [0,1)^3
        double value = 0;
        openvdb::Vec3d g(0.0);
        for (int di = 0; di < 2; ++di)
            for (int dj = 0; dj < 2; ++dj)
                for (int dk = 0; dk < 2; ++dk) {
                    // Weight of corner (di,dj,dk): Π (d ? t : 1−t); slope ±1 per axis.
                    const double wx = di ? t[0] : 1 - t[0], sx = di ? 1 : -1;
                    const double wy = dj ? t[1] : 1 - t[1], sy = dj ? 1 : -1;
                    const double wz = dk ? t[2] : 1 - t[2], sz = dk ? 1 : -1;
                    const double f = acc_[a].getValue(b.offsetBy(di, dj, dk));
                    value += wx * wy * wz * f;
                    if (grad) {
                        g[0] += sx * wy * wz * f;
                        g[1] += wx * sy * wz * f;
                        g[2] += wx * wy * sz * f;
                    }
                }
        // Beyond the last samples the field is their value times the ghost: its gradient
        // across the wall is the ghost's slope, along it the samples' scaled.
        if (grad)
            for (int c = 0; c < 3; ++c) {
                double others = 1;
                for (int e = 0; e < 3; ++e)
                    if (e != c) others *= ghost[e];
                (*grad)[c] = beyond[c] ? value * slope[c] * others : g[c] * others * ghost[c];
            }
        return value * ghost[0] * ghost[1] * ghost[2];
    }
    openvdb::Vec3d velocity(const openvdb::Vec3d& s) const {
        return {component(0, s), component(1, s), component(2, s)};
    }

private:
    std::array<openvdb::FloatGrid::ConstAccessor, 3> acc_;
    openvdb::Coord cells_;
    WallGhost walls_;
};

}  // namespace capillary
