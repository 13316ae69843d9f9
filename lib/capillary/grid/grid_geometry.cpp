#include "capillary/grid/grid_geometry.h"

#include <cmath>

namespace capillary {

GridGeometry::GridGeometry(const std::array<double, 3>& min, const std::array<double, 3>& max,
                           double dx)
    : min_(min[0], min[1], min[2]), dx_(dx) {
    for (int a = 0; a < 3; ++a) cells_[a] = std::max(1, int(std::lround((max[a] - min[a]) / dx)));
    transform_ = openvdb::math::Transform::createLinearTransform(dx);
    transform_->postTranslate(min_ + openvdb::Vec3d(0.5 * dx));
}

}  // namespace capillary
