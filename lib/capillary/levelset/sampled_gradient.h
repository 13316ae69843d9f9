// capillary/levelset/sampled_gradient.h — the gradient of a level set at any point.
//
//   openvdb::Vec3d grad = sampledGradient(accessor, geometry, x);
//
// Central differences, half a voxel either side along each axis, of the trilinear
// interpolant (OpenVDB tools::BoxSampler): the gradient at a point between cell centres,
// which the contact-angle stage and the ghost particles read at wall points
// (levelset/contact_angle.h, fluid_sdf.h).
#pragma once

#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

namespace capillary {

template <typename Accessor>
openvdb::Vec3d sampledGradient(const Accessor& acc, const GridGeometry& g,
                               const openvdb::Vec3d& x) {
    const double dx = g.dx();
    openvdb::Vec3d grad;
    for (int a = 0; a < 3; ++a) {
        openvdb::Vec3d e(0.0);
        e[a] = 0.5 * dx;
        grad[a] = (openvdb::tools::BoxSampler::sample(acc, g.worldToIndex(x + e)) -
                   openvdb::tools::BoxSampler::sample(acc, g.worldToIndex(x - e))) /
                  dx;
    }
    return grad;
}

}  // namespace capillary
