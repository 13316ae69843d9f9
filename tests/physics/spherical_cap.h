// The spherical cap of a sessile drop, fitted to its surface: apparent contact angle,
// base radius, and the cap that a volume makes at an angle.
#pragma once

#include "capillary/grid/grid_geometry.h"

#include <Eigen/Dense>
#include <openvdb/openvdb.h>

#include <cmath>
#include <vector>

namespace capillary::test {

struct SphericalCap {
    double centreHeight = 0;  // m, of the sphere's centre above the wall (< 0 below)
    double radius = 0;        // m
    int points = 0;           // surface points in the fit
    // Apparent contact angle through the liquid (radians): cos θ = −centreHeight/radius.
    double angle() const { return std::acos(std::clamp(-centreHeight / radius, -1.0, 1.0)); }
    double baseRadius() const {
        return std::sqrt(std::max(0.0, radius * radius - centreHeight * centreHeight));
    }
};

// The cap of volume V at contact angle θ: sphere radius R from
// V = π R³ (2 + cos θ)(1 − cos θ)² / 3, base radius a = R sin θ.
inline double capSphereRadius(double volume, double theta) {
    const double c = std::cos(theta);
    return std::cbrt(3 * volume / (M_PI * (2 + c) * (1 - c) * (1 - c)));
}
inline double capBaseRadius(double volume, double theta) {
    return capSphereRadius(volume, theta) * std::sin(theta);
}

// Fits a sphere centred on the vertical axis through `axis` (x, z) to the zero crossings
// of φ along the grid's edges at heights above `wall + skip` (the contact region, where
// the wall bends the surface, is left out): |x − (axis, c)|² = R² is linear in c and
// R² − c² (least squares). Heights are measured along +y from the wall plane y = wall.
inline SphericalCap fitSphericalCap(const openvdb::FloatGrid& phi, const GridGeometry& g,
                                    double wall, double skip, double axisX = 0, double axisZ = 0) {
    std::vector<openvdb::Vec3d> pts;
    auto acc = phi.getConstAccessor();
    for (auto it = phi.cbeginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        if (!g.insideDomain(c)) continue;
        const double p0 = *it;
        for (int a = 0; a < 3; ++a) {
            openvdb::Coord n = c;
            n[a] += 1;
            if (!g.insideDomain(n)) continue;
            const double p1 = acc.getValue(n);
            if ((p0 < 0) == (p1 < 0)) continue;
            const double t = p0 / (p0 - p1);
            const openvdb::Vec3d x = g.cellCenter(c) * (1 - t) + g.cellCenter(n) * t;
            if (x[1] - wall > skip) pts.push_back(x);
        }
    }
    SphericalCap cap;
    cap.points = int(pts.size());
    if (pts.size() < 3) return cap;
    Eigen::MatrixXd A(pts.size(), 2);
    Eigen::VectorXd b(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        const double dx = pts[i][0] - axisX, dz = pts[i][2] - axisZ, y = pts[i][1] - wall;
        A(Eigen::Index(i), 0) = 2 * y;
        A(Eigen::Index(i), 1) = 1;
        b(Eigen::Index(i)) = dx * dx + dz * dz + y * y;
    }
    const Eigen::Vector2d s = A.colPivHouseholderQr().solve(b);
    cap.centreHeight = s[0];
    cap.radius = std::sqrt(std::max(0.0, s[1] + s[0] * s[0]));
    return cap;
}

}  // namespace capillary::test
