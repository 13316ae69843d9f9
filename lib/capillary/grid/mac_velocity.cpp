#include "capillary/grid/mac_velocity.h"

namespace capillary {

MacVelocity MacVelocity::create(const GridGeometry& g, const openvdb::MaskGrid& band) {
    MacVelocity u;
    for (int a = 0; a < 3; ++a) {
        u.comp[a] = openvdb::FloatGrid::create(/*background=*/0.f);
        u.comp[a]->setTransform(g.transform());
        u.comp[a]->tree().topologyUnion(band.tree());
    }
    return u;
}

MacVelocity MacVelocity::deepCopy() const {
    MacVelocity u;
    for (int a = 0; a < 3; ++a) u.comp[a] = comp[a]->deepCopy();
    return u;
}

}  // namespace capillary
