#include "capillary/sim/velocity_extrapolation.h"

#include "capillary/geometry/solid_fractions.h"

#include <openvdb/tree/LeafManager.h>

namespace capillary {

namespace {

using openvdb::Coord;
using openvdb::FloatGrid;

// Solid faces this deep (voxels) take the free-slip ghost: a particle at a solid's
// surface samples faces up to one voxel inside it (trilinear, staggered by half a
// voxel), and 1.5 covers walls that are not on grid planes.
constexpr double kMirroredDepthVoxels = 1.5;

// Step 1: a valid-mask grid (value 1 valid, 0 not) on the component's topology. A wall
// face is closed (w = 0), but beside a fluid cell it is valid with its value, 0: what the
// plane of symmetry a wall stands for holds there (header).
openvdb::Int32Grid::Ptr validFaces(const GridGeometry& g, int a, const FloatGrid& w,
                                   const FluidCellIndex& cells, FloatGrid& u) {
    auto valid = openvdb::Int32Grid::create(0);
    valid->tree().topologyUnion(u.tree());
    openvdb::tree::LeafManager<openvdb::Int32Tree> leaves(valid->tree());
    leaves.foreach ([&](openvdb::Int32Tree::LeafNodeType& leaf, size_t) {
        auto wAcc = w.getConstAccessor();
        FluidCellIndex::Reader rows = cells.reader();
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const Coord hi = it.getCoord();
            Coord lo = hi;
            lo[a] -= 1;
            const bool fluidBeside = rows.row(lo) >= 0 || rows.row(hi) >= 0;
            const bool wall = g.isWallNormalFace(hi, a);
            it.setValue(fluidBeside && (wAcc.getValue(hi) > 0 || wall));
            if (wall && fluidBeside) u.tree().setValueOnly(hi, 0.f);
        }
    });
    return valid;
}

// Step 2: one breadth-first layer; returns the number of faces newly filled. With
// `linear`, a neighbour nb = c + s·e_d that has a valid face beyond it too (c + 2s·e_d)
// offers the linear extrapolation 2u(nb) − u(nb + s·e_d) instead of u(nb).
size_t extendOneLayer(const GridGeometry& g, int a, FloatGrid& u, openvdb::Int32Grid& valid,
                      bool linear) {
    const FloatGrid::Ptr uOld = u.deepCopy();
    const openvdb::Int32Grid::Ptr validOld = valid.deepCopy();
    std::atomic<size_t> filled{0};
    openvdb::tree::LeafManager<openvdb::FloatTree> leaves(u.tree());
    leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
        auto uAcc = uOld->getConstAccessor();
        auto vAcc = validOld->getConstAccessor();
        auto vOut = valid.getAccessor();  // distinct voxels per leaf: no write conflicts
        size_t n = 0;
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const Coord c = it.getCoord();
            if (vAcc.getValue(c)) continue;
            double sum = 0;
            int count = 0;
            for (int d = 0; d < 6; ++d) {
                Coord nb = c;
                nb[d / 2] += (d % 2) ? 1 : -1;
                if (!vAcc.getValue(nb)) continue;
                double value = uAcc.getValue(nb);
                if (linear) {
                    Coord nb2 = nb;
                    nb2[d / 2] += (d % 2) ? 1 : -1;
                    if (vAcc.getValue(nb2)) value = 2 * value - uAcc.getValue(nb2);
                }
                sum += value;
                ++count;
            }
            if (count) {
                // On a wall normal to a the symmetry makes u_a odd: 0 (header).
                it.setValue(g.isWallNormalFace(c, a) ? 0.f : float(sum / count));
                vOut.setValueOnly(c, 1);
                ++n;
            }
        }
        filled += n;
    });
    return filled;
}

// Steps 2 and the zeroing of unreached faces, for one component.
void extendComponent(const GridGeometry& g, int a, FloatGrid& u, openvdb::Int32Grid& valid,
                     int layers) {
    for (int layer = 0; layer < layers; ++layer)
        if (extendOneLayer(g, a, u, valid, /*linear=*/layer == 0) == 0) break;
    openvdb::tree::LeafManager<openvdb::FloatTree> leaves(u.tree());
    leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
        auto vAcc = valid.getConstAccessor();
        for (auto it = leaf.beginValueOn(); it; ++it)
            if (!vAcc.getValue(it.getCoord())) it.setValue(0.f);
    });
}

}  // namespace

void fillEmptyFaces(const GridGeometry& g, const MacVelocity& mass, int layers, MacVelocity& u) {
    for (int a = 0; a < 3; ++a) {
        auto valid = openvdb::Int32Grid::create(0);
        valid->tree().topologyUnion(u.comp[a]->tree());
        openvdb::tree::LeafManager<openvdb::Int32Tree> leaves(valid->tree());
        leaves.foreach ([&](openvdb::Int32Tree::LeafNodeType& leaf, size_t) {
            auto m = mass.comp[a]->getConstAccessor();
            for (auto it = leaf.beginValueOn(); it; ++it)
                it.setValue(m.getValue(it.getCoord()) > 0);
        });
        extendComponent(g, a, *u.comp[a], *valid, layers);
    }
}

void extrapolateVelocity(const GridGeometry& g, const SolidSet& solids,
                         const std::array<FloatGrid::Ptr, 3>& faceWeights,
                         const FluidCellIndex& cells, int layers, bool noSlip, MacVelocity& u) {
    for (int a = 0; a < 3; ++a) {
        auto valid = validFaces(g, a, *faceWeights[a], cells, *u.comp[a]);
        extendComponent(g, a, *u.comp[a], *valid, layers);
    }

    // Step 3: solid and wall constraint, reading the extrapolated field.
    const MacVelocity uExt = u.deepCopy();
    for (int a = 0; a < 3; ++a) {
        openvdb::tree::LeafManager<openvdb::FloatTree> leaves(u.comp[a]->tree());
        leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
            auto w = faceWeights[a]->getConstAccessor();
            MacSampler sampler(uExt, g, WallGhost::FreeSlip);  // free-slip images only
            for (auto it = leaf.beginValueOn(); it; ++it) {
                const Coord c = it.getCoord();
                if (g.isWallFace(c, a)) {
                    it.setValue(0.f);
                    continue;
                }
                if (w.getValue(c) > 0) continue;
                const openvdb::Vec3d x = g.faceCenter(c, a);
                // A closed face lying in a solid's surface (|φs| at roundoff) is a solid
                // face too, as geometry/solid_fractions.h closes it.
                if (solids.empty()) continue;
                const double phiS = solids.phi(x);
                if (phiS > solidSurfaceTolerance(g.dx())) continue;
                if (noSlip) {
                    it.setValue(float(solids.velocity(x)[a]));
                    continue;
                }
                // The free-slip ghost (header): the fluid's velocity at the mirror image
                // of the face in the solid's surface, for the faces that particles at
                // the surface sample; deeper ones keep the breadth-first value.
                const openvdb::Vec3d n = solids.normal(x, 0.25 * g.dx());
                openvdb::Vec3d s = c.asVec3d();
                s[a] -= 0.5;
                if (phiS > -kMirroredDepthVoxels * g.dx()) s = g.worldToIndex(x - 2 * phiS * n);
                const openvdb::Vec3d v = sampler.velocity(s);
                const openvdb::Vec3d us = solids.velocity(x);
                it.setValue(float(v[a] - (v - us).dot(n) * n[a]));
            }
        });
    }
}

}  // namespace capillary
