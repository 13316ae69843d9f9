// capillary/geometry/analytic_shape.h — signed distance to the scene's analytic shapes.
//
//   double phi = signedDistance(shape, x);   // < 0 inside, metres
//
// Box: exact Euclidean distance (inside: minus the distance to the nearest face).
// Sphere: |x − c| − r.  Half-space: (x − p)·n, solid where negative (n points into air).
#pragma once

#include "capillary/core/scene.h"

#include <openvdb/openvdb.h>

namespace capillary {

inline openvdb::Vec3d toVec(const Vec3d& v) { return openvdb::Vec3d(v[0], v[1], v[2]); }

inline double signedDistance(const Shape& s, const openvdb::Vec3d& x) {
    switch (s.kind) {
        case ShapeKind::Sphere:
            return (x - toVec(s.center)).length() - s.radius;
        case ShapeKind::HalfSpace:
            return (x - toVec(s.point)).dot(toVec(s.normal));
        case ShapeKind::Box: {
            const openvdb::Vec3d c = 0.5 * (toVec(s.min) + toVec(s.max));
            const openvdb::Vec3d h = 0.5 * (toVec(s.max) - toVec(s.min));
            openvdb::Vec3d q;
            for (int a = 0; a < 3; ++a) q[a] = std::abs(x[a] - c[a]) - h[a];
            openvdb::Vec3d qp(std::max(q[0], 0.0), std::max(q[1], 0.0), std::max(q[2], 0.0));
            return qp.length() + std::min(std::max(q[0], std::max(q[1], q[2])), 0.0);
        }
    }
    return 0;
}

// Outward unit normal (gradient of the SDF) by central differences of step h.
inline openvdb::Vec3d signedDistanceGradient(const Shape& s, const openvdb::Vec3d& x, double h) {
    openvdb::Vec3d g;
    for (int a = 0; a < 3; ++a) {
        openvdb::Vec3d e(0.0);
        e[a] = h;
        g[a] = (signedDistance(s, x + e) - signedDistance(s, x - e)) / (2 * h);
    }
    const double len = g.length();
    return len > 0 ? g / len : openvdb::Vec3d(0, 1, 0);
}

}  // namespace capillary
