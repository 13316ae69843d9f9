// capillary/geometry/solid_set.h — all solids of a scene as one signed distance φs.
//
//   SolidSet solids(scene.colliders);
//   double phi = solids.phi(x);              // min over colliders, < 0 inside a solid
//   openvdb::Vec3d us = solids.velocity(x);  // velocity of the solid at x (m/s)
//
// The domain walls are not part of φs: they are handled exactly on the MAC faces
// (GridGeometry::isWallFace), which is both cheaper and sharper.
// Simplified (until the moving-collider issue): analytic colliders are static, so
// velocity() is zero; the pressure and extrapolation stages already read it so that
// moving colliders only have to provide it.
#pragma once

#include "capillary/geometry/analytic_shape.h"

#include <vector>

namespace capillary {

class SolidSet {
public:
    SolidSet() = default;
    explicit SolidSet(std::vector<Collider> colliders) : colliders_(std::move(colliders)) {}

    bool empty() const { return colliders_.empty(); }
    double phi(const openvdb::Vec3d& x) const {
        double d = std::numeric_limits<double>::max();
        for (const Collider& c : colliders_) d = std::min(d, signedDistance(c.shape, x));
        return d;
    }
    // Outward normal of the nearest solid at x.
    openvdb::Vec3d normal(const openvdb::Vec3d& x, double h) const {
        const Collider* best = nullptr;
        double d = std::numeric_limits<double>::max();
        for (const Collider& c : colliders_) {
            const double di = signedDistance(c.shape, x);
            if (di < d) { d = di; best = &c; }
        }
        return best ? signedDistanceGradient(best->shape, x, h) : openvdb::Vec3d(0, 1, 0);
    }
    openvdb::Vec3d velocity(const openvdb::Vec3d& /*x*/) const { return openvdb::Vec3d(0.0); }
    // The viscosity multiplier of skin roughness at x: that of the nearest collider
    // whose band (roughness.band_voxels · dx outside its surface, and all of its inside)
    // holds x; 1 where no band does.
    double roughnessMultiplier(const openvdb::Vec3d& x, double dx) const {
        double m = 1, nearest = std::numeric_limits<double>::max();
        for (const Collider& c : colliders_) {
            const double d = signedDistance(c.shape, x);
            if (d <= c.roughness.bandVoxels * dx && d < nearest) {
                nearest = d;
                m = c.roughness.viscosityMultiplier;
            }
        }
        return m;
    }
    double maxRoughnessMultiplier() const {
        double m = 1;
        for (const Collider& c : colliders_) m = std::max(m, c.roughness.viscosityMultiplier);
        return m;
    }

private:
    std::vector<Collider> colliders_;
};

}  // namespace capillary
