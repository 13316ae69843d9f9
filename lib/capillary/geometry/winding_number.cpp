// capillary/geometry/winding_number.cpp — see winding_number.h.
#include "capillary/geometry/winding_number.h"

#include "capillary/core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace capillary {

using openvdb::Vec3d;

namespace {
constexpr uint32_t kLeafTriangles = 8;
}

WindingNumber::WindingNumber(const std::vector<Vec3d>& points,
                             const std::vector<std::array<uint32_t, 3>>& triangles, double beta)
    : points_(points), triangles_(triangles), beta_(beta) {
    CAPILLARY_REQUIRE(!triangles_.empty(), "WindingNumber", "the mesh has no triangles");
    CAPILLARY_REQUIRE(beta_ > 1, "WindingNumber", "beta must be > 1");
    std::vector<Vec3d> centres(triangles_.size());
    for (size_t t = 0; t < triangles_.size(); ++t) {
        const auto& c = triangles_[t];
        centres[t] = (points_[c[0]] + points_[c[1]] + points_[c[2]]) / 3.0;
    }
    order_.resize(triangles_.size());
    for (uint32_t t = 0; t < order_.size(); ++t) order_[t] = t;
    nodes_.reserve(4 * triangles_.size() / kLeafTriangles + 2);
    build(0, uint32_t(order_.size()), centres);
    rank_.resize(order_.size());
    for (uint32_t i = 0; i < order_.size(); ++i) rank_[order_[i]] = i;
}

// Builds the node over order_[begin, end) and returns its index.
int32_t WindingNumber::build(uint32_t begin, uint32_t end, const std::vector<Vec3d>& centres) {
    const int32_t index = int32_t(nodes_.size());
    nodes_.emplace_back();
    Node node;
    node.begin = begin;
    node.end = end;
    double area = 0;
    Vec3d lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (uint32_t i = begin; i < end; ++i) {
        const auto& c = triangles_[order_[i]];
        const Vec3d an = 0.5 * (points_[c[1]] - points_[c[0]]).cross(points_[c[2]] - points_[c[0]]);
        const double a = an.length();
        node.areaNormal += an;
        node.centroid += a * centres[order_[i]];
        area += a;
        lo = openvdb::math::minComponent(lo, centres[order_[i]]);
        hi = openvdb::math::maxComponent(hi, centres[order_[i]]);
    }
    node.centroid = area > 0 ? node.centroid / area : 0.5 * (lo + hi);
    for (uint32_t i = begin; i < end; ++i)
        for (uint32_t k : triangles_[order_[i]])
            node.radius = std::max(node.radius, (points_[k] - node.centroid).length());
    if (end - begin > kLeafTriangles) {
        const Vec3d e = hi - lo;
        const int axis = e[0] >= e[1] && e[0] >= e[2] ? 0 : (e[1] >= e[2] ? 1 : 2);
        const uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(
            order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
            [&](uint32_t a, uint32_t b) { return centres[a][axis] < centres[b][axis]; });
        node.left = build(begin, mid, centres);
        node.right = build(mid, end, centres);
    }
    nodes_[size_t(index)] = node;
    return index;
}

// Signed solid angle of triangle t at x (Van Oosterom & Strackee 1983).
double WindingNumber::solidAngle(uint32_t t, const Vec3d& x) const {
    const auto& c = triangles_[t];
    const Vec3d a = points_[c[0]] - x, b = points_[c[1]] - x, d = points_[c[2]] - x;
    const double la = a.length(), lb = b.length(), ld = d.length();
    const double num = a.dot(b.cross(d));
    const double den = la * lb * ld + a.dot(b) * ld + b.dot(d) * la + d.dot(a) * lb;
    return 2 * std::atan2(num, den);
}

double WindingNumber::at(const Vec3d& x, int64_t skipTriangle) const {
    CAPILLARY_REQUIRE(skipTriangle < int64_t(triangles_.size()), "WindingNumber",
                      "the triangle to skip is out of range");
    double omega = 0;
    int32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[size_t(stack[--top])];
        const Vec3d r = n.centroid - x;
        const double d = r.length();
        const bool holdsSkipped = skipTriangle >= 0 && rank_[size_t(skipTriangle)] >= n.begin &&
                                  rank_[size_t(skipTriangle)] < n.end;
        if (d > beta_ * n.radius && !holdsSkipped) {
            omega += n.areaNormal.dot(r) / (d * d * d);
        } else if (n.left < 0) {
            for (uint32_t i = n.begin; i < n.end; ++i)
                if (int64_t(order_[i]) != skipTriangle) omega += solidAngle(order_[i], x);
        } else {
            stack[top++] = n.left;
            stack[top++] = n.right;
        }
    }
    return omega / (4 * M_PI);
}

double WindingNumber::exactAt(const Vec3d& x) const {
    double omega = 0;
    for (uint32_t t = 0; t < triangles_.size(); ++t) omega += solidAngle(t, x);
    return omega / (4 * M_PI);
}

}  // namespace capillary
