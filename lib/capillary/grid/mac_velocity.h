// capillary/grid/mac_velocity.h — the staggered (MAC) velocity on sparse OpenVDB trees.
//
//   MacVelocity u = MacVelocity::create(geometry, bandMask);
//   MacSampler s(u);                                  // one per thread
//   openvdb::Vec3d v = s.velocity(geometry.worldToIndex(x));
//
// Component a is a FloatGrid whose voxel (i,j,k) holds u_a on the face at index
// position ijk − ½e_a (see grid_geometry.h). All three share the band's topology.
// Sampling is trilinear in each component's own lattice, which is exact for the
// piecewise-trilinear field that the particle↔grid transfers assume.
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

// Trilinear weight of a lattice point at offset d (index units).
inline double hat(double d) { return std::max(0.0, 1.0 - std::abs(d)); }

class MacSampler {
public:
    explicit MacSampler(const MacVelocity& u)
        : acc_{u.comp[0]->getConstAccessor(), u.comp[1]->getConstAccessor(),
               u.comp[2]->getConstAccessor()} {}

    // Component a at index-space position s; if grad != nullptr, also ∇u_a in index
    // units (divide by dx for world units).
    double component(int a, const openvdb::Vec3d& s, openvdb::Vec3d* grad = nullptr) const {
        openvdb::Vec3d q = s;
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
        if (grad) *grad = g;
        return value;
    }
    openvdb::Vec3d velocity(const openvdb::Vec3d& s) const {
        return {component(0, s), component(1, s), component(2, s)};
    }

private:
    std::array<openvdb::FloatGrid::ConstAccessor, 3> acc_;
};

}  // namespace capillary
