#include "capillary/geometry/wetting.h"

#include "capillary/core/error.h"
#include "capillary/geometry/analytic_shape.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace capillary {

namespace {
constexpr double kRadiansPerDegree = M_PI / 180.0;
}

bool hasVaryingContactAngle(const Collider& c) {
    return !c.contactAngleRegions.empty() || !c.contactAngleVertices.empty();
}

double backgroundContactAngle(const Collider& c) {
    if (!c.contactAngleDegrees) return std::numeric_limits<double>::quiet_NaN();
    return *c.contactAngleDegrees * kRadiansPerDegree;
}

double surfaceContactAngle(const Collider& c, const openvdb::Vec3d& p) {
    if (!c.contactAngleDegrees) return std::numeric_limits<double>::quiet_NaN();
    for (const Collider::ContactAngleRegion& r : c.contactAngleRegions)
        if (signedDistance(r.shape, p) <= 0) return r.degrees * kRadiansPerDegree;
    return backgroundContactAngle(c);
}

std::vector<double> vertexContactAngles(const Collider& c, const TriangleMesh& rest) {
    std::vector<double> angle(rest.points.size());
    for (size_t i = 0; i < angle.size(); ++i) angle[i] = surfaceContactAngle(c, rest.points[i]);
    if (c.contactAngleVertices.empty()) return angle;
    std::vector<double> fileAngle;
    try {
        fileAngle = readVertexContactAngles(c.contactAngleVertices, rest.pointOfFileVertex.size());
    } catch (const Error& e) {  // name the scene key too
        throw Error(c.name + ".contact_angle_vertices", e.what());
    }
    std::vector<bool> set(angle.size(), false);
    for (size_t v = 0; v < fileAngle.size(); ++v) {
        const uint32_t i = rest.pointOfFileVertex[v];
        if (set[i]) continue;  // merged vertices: the first value
        angle[i] = fileAngle[v] * kRadiansPerDegree;
        set[i] = true;
    }
    return angle;
}

std::vector<double> readVertexContactAngles(const std::string& path, size_t vertices) {
    std::ifstream in(path);
    CAPILLARY_REQUIRE(in, path,
                      "cannot read the contact-angle vertex file (missing or unreadable)");
    std::vector<double> angle;
    angle.reserve(vertices);
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string w;
        while (words >> w) {
            double v = 0;
            const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
            CAPILLARY_REQUIRE(ec == std::errc() && end == w.data() + w.size() && std::isfinite(v),
                              fmt::format("{}:{}", path, lineNo),
                              fmt::format("expected a contact angle in degrees, found '{}'", w));
            CAPILLARY_REQUIRE(
                v >= 0 && v <= 180, fmt::format("{}:{}", path, lineNo),
                fmt::format("expected a contact angle in [0, 180] deg, found {} (vertex {})", v,
                            angle.size()));
            angle.push_back(v);
        }
    }
    CAPILLARY_REQUIRE(
        angle.size() == vertices, path,
        fmt::format("expected one contact angle per vertex of the mesh file ({}), found {}",
                    vertices, angle.size()));
    return angle;
}

}  // namespace capillary
