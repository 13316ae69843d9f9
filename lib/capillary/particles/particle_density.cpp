#include "capillary/particles/particle_density.h"

#include <openvdb/tree/LeafManager.h>

namespace capillary {

openvdb::FloatGrid::Ptr densityCorrectionDivergence(
    const GridGeometry& g, const openvdb::FloatGrid& phi, const MacVelocity& mass,
    const openvdb::MaskGrid& band, const SolidSet& solids, double n0, double beta, double dt) {
    if (beta <= 0 || dt <= 0) return nullptr;
    auto target = openvdb::FloatGrid::create(0.f);
    target->setTransform(g.transform());
    target->tree().topologyUnion(band.tree());
    openvdb::tree::LeafManager<openvdb::FloatTree> leaves(target->tree());
    leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
        auto phiAcc = phi.getConstAccessor();
        std::array<openvdb::FloatGrid::ConstAccessor, 3> m{mass.comp[0]->getConstAccessor(),
                                                           mass.comp[1]->getConstAccessor(),
                                                           mass.comp[2]->getConstAccessor()};
        for (auto it = leaf.beginValueOn(); it; ++it) {
            const openvdb::Coord c = it.getCoord();
            if (phiAcc.getValue(c) > -1.5 * g.dx()) continue;
            // The face kernels reach one cell beyond the cell: they must not cross a
            // solid, where no particles can be and the mass reads low (across a domain
            // wall the particles' images fill them, particles/transfers.h).
            if (!solids.empty() && solids.phi(g.cellCenter(c)) < 1.5 * g.dx()) continue;
            double n = 0;
            for (int a = 0; a < 3; ++a) {
                openvdb::Coord up = c;
                up[a] += 1;
                n += m[a].getValue(c) + m[a].getValue(up);
            }
            n /= 6;
            it.setValue(float(beta / dt * std::clamp(n / n0 - 1, -1.0, 1.0)));
        }
    });
    return target;
}

}  // namespace capillary
