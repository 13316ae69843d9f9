#include "capillary/solvers/control_volume_fractions.h"

#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace capillary {

namespace {

// The liquid fraction clamp(½ − ψ/(dx/2), 0, 1) of the sub-cube (side dx/2) centred on
// index-space point q (see the header).
class SubCubeFraction {
public:
    SubCubeFraction(const GridGeometry& g, const openvdb::FloatGrid& phi, const SolidSet& solids)
        : g_(g), acc_(phi.getConstAccessor()), solids_(solids) {}

    double operator()(const openvdb::Vec3d& q) const {
        const openvdb::Vec3d x = g_.indexToWorld(q);
        const double solid = std::min(solids_.phi(x), g_.wallDistance(x));
        const double psi = std::max(double(openvdb::tools::BoxSampler::sample(acc_, q)), -solid);
        return std::clamp(0.5 - psi / (0.5 * g_.dx()), 0.0, 1.0);
    }

private:
    const GridGeometry& g_;
    openvdb::FloatGrid::ConstAccessor acc_;
    const SolidSet& solids_;
};

// Sub-cube o (bits: +¼ along x, y, z when set, −¼ otherwise) of voxel c.
openvdb::Vec3d subCubeCentre(const openvdb::Coord& c, int o) {
    return c.asVec3d() +
           openvdb::Vec3d(o & 1 ? 0.25 : -0.25, o & 2 ? 0.25 : -0.25, o & 4 ? 0.25 : -0.25);
}

openvdb::FloatGrid::Ptr emptyOn(const GridGeometry& g, const openvdb::MaskGrid& region) {
    openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(0.f);
    grid->setTransform(g.transform());
    grid->tree().topologyUnion(region.tree());
    return grid;
}

}  // namespace

ControlVolumeFractions ControlVolumeFractions::compute(const GridGeometry& g,
                                                       const openvdb::FloatGrid& phi,
                                                       const SolidSet& solids,
                                                       const openvdb::MaskGrid& region) {
    ControlVolumeFractions v;
    v.cell = emptyOn(g, region);
    for (int a = 0; a < 3; ++a) {
        v.face[size_t(a)] = emptyOn(g, region);
        v.edge[size_t(a)] = emptyOn(g, region);
    }
    // Every sub-cube is shared by eight control volumes, so ψ is evaluated once per
    // sub-cube: sub[o] at voxel c holds sub-cube o of c, over the region and the voxels
    // below it (faces and edges reach half a voxel down).
    openvdb::MaskGrid reach(region);
    openvdb::tools::dilateActiveValues(reach.tree(), 1, openvdb::tools::NN_FACE_EDGE_VERTEX,
                                       openvdb::tools::IGNORE_TILES);
    reach.tree().voxelizeActiveTiles();
    std::array<openvdb::FloatGrid::Ptr, 8> sub;
    for (auto& grid : sub) grid = emptyOn(g, reach);
    {
        openvdb::tree::LeafManager<openvdb::FloatTree> leaves(sub[0]->tree());
        leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
            const SubCubeFraction fraction(g, phi, solids);
            std::array<openvdb::FloatTree::LeafNodeType*, 8> l;
            for (int o = 0; o < 8; ++o)
                l[size_t(o)] = sub[size_t(o)]->tree().probeLeaf(leaf.origin());
            for (auto it = leaf.beginValueOn(); it; ++it)
                for (int o = 0; o < 8; ++o)
                    l[size_t(o)]->setValueOnly(it.pos(),
                                               float(fraction(subCubeCentre(it.getCoord(), o))));
        });
    }
    // A control volume centred at c + δ, δ_a ∈ {0, −½}: along an axis with δ_a = 0 its
    // sub-cubes are voxel c's two (−¼, +¼); with δ_a = −½ they are the +¼ one of c − e_a
    // and the −¼ one of c.
    openvdb::tree::LeafManager<openvdb::FloatTree> leaves(v.cell->tree());
    leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
        std::vector<openvdb::FloatGrid::ConstAccessor> acc;
        for (const auto& grid : sub) acc.push_back(grid->getConstAccessor());
        auto fraction = [&](const openvdb::Coord& c, int halfDown) {  // bit a: δ_a = −½
            double sum = 0;
            for (int k = 0; k < 8; ++k) {  // bit a of k: which of the two sub-cubes along a
                openvdb::Coord voxel = c;
                int o = 0;
                for (int a = 0; a < 3; ++a) {
                    const bool second = k >> a & 1;
                    if (halfDown >> a & 1) {
                        if (!second) voxel[a] -= 1;  // the +¼ sub-cube of c − e_a
                        o |= second ? 0 : 1 << a;
                    } else {
                        o |= second ? 1 << a : 0;
                    }
                }
                sum += acc[size_t(o)].getValue(voxel);
            }
            return sum / 8;
        };
        std::array<openvdb::FloatTree::LeafNodeType*, 3> face, edge;
        for (int a = 0; a < 3; ++a) {
            face[size_t(a)] = v.face[size_t(a)]->tree().probeLeaf(leaf.origin());
            edge[size_t(a)] = v.edge[size_t(a)]->tree().probeLeaf(leaf.origin());
        }
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const openvdb::Coord c = it.getCoord();
            it.setValue(float(fraction(c, 0)));
            for (int a = 0; a < 3; ++a) {
                face[size_t(a)]->setValueOnly(it.pos(), float(fraction(c, 1 << a)));
                edge[size_t(a)]->setValueOnly(it.pos(), float(fraction(c, 7 & ~(1 << a))));
            }
        }
    });
    return v;
}

}  // namespace capillary
