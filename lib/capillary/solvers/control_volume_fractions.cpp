#include "capillary/solvers/control_volume_fractions.h"

#include <openvdb/tools/Interpolation.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <limits>

namespace capillary {

namespace {

// Liquid fraction of the dx-cube centred on index-space point s (see the header).
class LiquidFraction {
public:
    LiquidFraction(const GridGeometry& g, const openvdb::FloatGrid& phi, const SolidSet& solids)
        : g_(g), acc_(phi.getConstAccessor()), solids_(solids) {}

    double operator()(const openvdb::Vec3d& s) const {
        const double h = 0.5 * g_.dx();
        double sum = 0;
        for (int i = 0; i < 8; ++i) {
            const openvdb::Vec3d q = s + openvdb::Vec3d(i & 1 ? 0.25 : -0.25, i & 2 ? 0.25 : -0.25,
                                                        i & 4 ? 0.25 : -0.25);
            const openvdb::Vec3d x = g_.indexToWorld(q);
            const double solid = std::min(solids_.phi(x), g_.wallDistance(x));
            const double psi =
                std::max(double(openvdb::tools::BoxSampler::sample(acc_, q)), -solid);
            sum += std::clamp(0.5 - psi / h, 0.0, 1.0);
        }
        return sum / 8;
    }

private:
    const GridGeometry& g_;
    openvdb::FloatGrid::ConstAccessor acc_;
    const SolidSet& solids_;
};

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
    // One leaf manager over the cell grid; the six others share its topology.
    openvdb::tree::LeafManager<openvdb::FloatTree> leaves(v.cell->tree());
    leaves.foreach([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
        const LiquidFraction fraction(g, phi, solids);
        std::array<openvdb::FloatTree::LeafNodeType*, 3> face, edge;
        for (int a = 0; a < 3; ++a) {
            face[size_t(a)] = v.face[size_t(a)]->tree().probeLeaf(leaf.origin());
            edge[size_t(a)] = v.edge[size_t(a)]->tree().probeLeaf(leaf.origin());
        }
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const openvdb::Vec3d c = it.getCoord().asVec3d();
            it.setValue(float(fraction(c)));
            for (int a = 0; a < 3; ++a) {
                face[size_t(a)]->setValueOnly(it.pos(), float(fraction(c + faceOffset(a))));
                edge[size_t(a)]->setValueOnly(it.pos(), float(fraction(c + edgeOffset(a))));
            }
        }
    });
    return v;
}

}  // namespace capillary
