// capillary/geometry/collider_motion.cpp — see collider_motion.h.
#include "capillary/geometry/collider_motion.h"

#include "capillary/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace capillary {

namespace {

using V3 = openvdb::Vec3d;  // capillary::Vec3d is the scene's std::array
using Quat = openvdb::math::Quat<double>;

// A keyframe step whose slerp angle is within this of a half turn of the quaternion (a
// rotation within ~0.1° of a full turn) has no reliable direction: math::slerp falls
// back to a normalised lerp of nearly opposite quaternions there and would jump.
constexpr double kFullTurnMargin = 1e-3;  // rad of quaternion angle

V3 toVdb(const Vec3d& a) { return V3(a[0], a[1], a[2]); }
bool finite(const V3& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// An Error's message without its "where: " prefix (to re-prefix it with the collider).
std::string withoutWhere(const Error& e) {
    const std::string what = e.what(), prefix = e.where() + ": ";
    return !e.where().empty() && what.compare(0, prefix.size(), prefix) == 0
               ? what.substr(prefix.size())
               : what;
}

// ---- sequences ----------------------------------------------------------------------

// The one integer conversion of a frame pattern ('d', 'i', 'u', 'x', 'X' or 'o', with
// flags, width and precision: %d, %04d, %5i); "%%" is a literal percent; anything else
// (no integer field, two, a %s, a '*' width or a length modifier) is an error.
char frameConversion(const std::string& pattern, const std::string& where) {
    const auto fail = [&](const std::string& why) {
        throw Error(
            where,
            fmt::format("the sequence pattern \"{}\" {}; it needs exactly one printf integer "
                        "field for the frame number, such as head.%04d.obj",
                        pattern, why));
    };
    char conversion = 0;
    int fields = 0;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            ++i;
            continue;
        }
        size_t j = i + 1;
        while (j < pattern.size() && std::strchr("-+ #0", pattern[j])) ++j;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
        if (j < pattern.size() && pattern[j] == '.') {
            ++j;
            while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
        }
        if (j >= pattern.size()) fail("ends in an unfinished % conversion");
        if (!std::strchr("diuxXo", pattern[j]))
            fail(fmt::format("has a conversion \"{}\" that is not a plain integer field",
                             pattern.substr(i, j - i + 1)));
        conversion = pattern[j];
        ++fields;
        i = j;
    }
    if (fields != 1) fail(fmt::format("has {} integer fields", fields));
    return conversion;
}

std::string frameFile(const std::string& pattern, int frame) {
    const int n = std::snprintf(nullptr, 0, pattern.c_str(), frame);
    std::string s(size_t(std::max(n, 0)) + 1, '\0');
    std::snprintf(s.data(), s.size(), pattern.c_str(), frame);
    s.resize(size_t(std::max(n, 0)));
    return s;
}

// Why `frame`'s topology differs from `first`'s ("" if it does not): the point count,
// then the triangles (count, then the first differing one), with the cause when it is
// loadTriangleMesh's repair (zero-area removal, duplicate merging, orientation).
std::string topologyDifference(const TriangleMesh& first, const TriangleMesh& frame) {
    std::string repair;
    if (frame.removedZeroAreaFaces != first.removedZeroAreaFaces)
        repair += fmt::format(
            " (zero-area face removal differs: {} face(s) removed here, {} in the first "
            "frame; a face that degenerates in one frame changes the triangle list)",
            frame.removedZeroAreaFaces, first.removedZeroAreaFaces);
    if (frame.reversedOrientation != first.reversedOrientation)
        repair +=
            fmt::format(" (this frame's faces {} reversed as wound inward, the first frame's {})",
                        frame.reversedOrientation ? "were" : "were not",
                        first.reversedOrientation ? "were" : "were not");
    if (frame.points.size() != first.points.size()) {
        std::string merged;
        if (frame.mergedDuplicatePoints != first.mergedDuplicatePoints)
            merged = fmt::format(" ({} duplicate points merged here, {} in the first frame)",
                                 frame.mergedDuplicatePoints, first.mergedDuplicatePoints);
        return fmt::format("{} points, the first frame has {}{}", frame.points.size(),
                           first.points.size(), merged);
    }
    if (frame.triangles.size() != first.triangles.size())
        return fmt::format("{} triangles, the first frame has {}{}", frame.triangles.size(),
                           first.triangles.size(), repair);
    for (size_t f = 0; f < first.triangles.size(); ++f) {
        const auto &a = frame.triangles[f], &b = first.triangles[f];
        if (a != b || frame.sourceFace[f] != first.sourceFace[f])
            return fmt::format(
                "triangle {} (file face {}) is ({}, {}, {}), the first frame's is ({}, {}, {}) "
                "(file face {}){}",
                f, frame.sourceFace[f], a[0], a[1], a[2], b[0], b[1], b[2], first.sourceFace[f],
                repair);
    }
    return "";
}

// The largest |b_i − a_i| over the points.
double maxDisplacement(const std::vector<V3>& a, const std::vector<V3>& b) {
    double d2 = 0;
    for (size_t i = 0; i < a.size(); ++i) d2 = std::max(d2, (b[i] - a[i]).lengthSqr());
    return std::sqrt(d2);
}

// ---- rigid keyframes ----------------------------------------------------------------

// The angle between unit quaternions as 4-vectors (the slerp's arc), accurate near 0
// and π where acos is not.
double quatArc(const Quat& a, const Quat& b) {
    double d2 = 0, s2 = 0;
    for (int k = 0; k < 4; ++k) {
        d2 += (a[k] - b[k]) * (a[k] - b[k]);
        s2 += (a[k] + b[k]) * (a[k] + b[k]);
    }
    return 2.0 * std::atan2(std::sqrt(d2), std::sqrt(s2));
}

// The rotation from a to b that slerp(a, b, s) = a·(a⁻¹b)^s sweeps (Hamilton products,
// as rotate): a⁻¹b = (cos Ω, sin Ω·n), so 2Ω radians about n, in a's body frame.
V3 relativeAxis(const Quat& a, const Quat& b) {
    const V3 va(a.x(), a.y(), a.z()), vb(b.x(), b.y(), b.z());
    return (a.w() * vb - b.w() * va - va.cross(vb)).unitSafe();
}

// v rotated by the unit quaternion q: v + 2w (u × v) + 2 u × (u × v), u = q's vector part.
V3 rotate(const Quat& q, const V3& v) {
    const V3 u(q.x(), q.y(), q.z());
    const V3 c = u.cross(v);
    return v + 2.0 * q.w() * c + 2.0 * u.cross(c);
}

}  // namespace

ColliderMotion::ColliderMotion(const MeshSource& source, std::string name,
                               const LoadMeshOptions& options)
    : name_(std::move(name)), source_(source) {
    CAPILLARY_REQUIRE(
        !(source.isSequence && !source.keyframes.empty()), name_,
        fmt::format("{}: a mesh sequence cannot also have rigid keyframes (use one or the other)",
                    source.file));
    if (source.isSequence) {
        loadSequence(options);
        return;
    }
    try {
        rest_ = loadTriangleMesh(source.file, source.scale, toVdb(source.offset), options);
    } catch (const Error& e) {
        throw Error(name_, fmt::format("{}: {}", source.file, withoutWhere(e)));
    }
    if (!source.keyframes.empty()) loadKeyframes();
}

void ColliderMotion::loadSequence(const LoadMeshOptions& options) {
    const MeshSource::Sequence& q = source_.sequence;
    const char conversion = frameConversion(source_.file, name_ + ".file");
    CAPILLARY_REQUIRE(q.last >= q.first, name_ + ".sequence.last",
                      fmt::format("{}: sequence last frame {} is before the first, {}",
                                  source_.file, q.last, q.first));
    CAPILLARY_REQUIRE(
        std::isfinite(q.fps) && q.fps > 0, name_ + ".sequence.fps",
        fmt::format("{}: sequence fps must be finite and > 0, got {}", source_.file, q.fps));
    CAPILLARY_REQUIRE(
        q.first >= 0 || !std::strchr("uxXo", conversion), name_ + ".sequence.first",
        fmt::format("{}: frame {} is negative but the pattern's %{} field is unsigned",
                    source_.file, q.first, conversion));
    for (int k = q.first;; ++k) {
        const std::string file = frameFile(source_.file, k);
        TriangleMesh frame;
        try {
            frame = loadTriangleMesh(file, source_.scale, toVdb(source_.offset), options);
        } catch (const Error& e) {
            throw Error(name_, fmt::format("{} (frame {}): {}", file, k, withoutWhere(e)));
        }
        // One frame that intersects itself (or was not checked) marks the sequence, so
        // that the SDF signs every pose by the winding number where needed (mesh_sdf.h).
        const int check =
            k == q.first
                ? frame.selfIntersectionCheck
                : (rest_.selfIntersectionCheck == 1 || frame.selfIntersectionCheck == 1
                       ? 1
                       : std::min(rest_.selfIntersectionCheck, frame.selfIntersectionCheck));
        if (k == q.first) {
            rest_ = frame;
        } else {
            const std::string diff = topologyDifference(rest_, frame);
            CAPILLARY_REQUIRE(diff.empty(), name_, fmt::format("{} (frame {}): {}", file, k, diff));
        }
        rest_.selfIntersectionCheck = check;
        framePoints_.push_back(std::move(frame.points));
        if (k == q.last) break;  // (not k <= last in the loop: last may be INT_MAX)
    }
    for (size_t i = 0; i < framePoints_.size(); ++i) knots_.push_back(double(i) / q.fps);
    for (size_t i = 0; i + 1 < framePoints_.size(); ++i)
        intervalSpeed_.push_back(maxDisplacement(framePoints_[i], framePoints_[i + 1]) * q.fps);
}

void ColliderMotion::loadKeyframes() {
    const auto& keys = source_.keyframes;
    pivot_ = toVdb(source_.pivot);
    CAPILLARY_REQUIRE(finite(pivot_), name_ + ".pivot", "has a non-finite coordinate");
    for (size_t i = 0; i < keys.size(); ++i) {
        const RigidKeyframe& k = keys[i];
        const std::string where = fmt::format("{}.keyframes[{}]", name_, i);  // + the scene key
        const V3 axis = toVdb(k.rotationAxis), translation = toVdb(k.translation);
        CAPILLARY_REQUIRE(std::isfinite(k.time), where + ".time",
                          fmt::format("must be finite, got {}", k.time));
        CAPILLARY_REQUIRE(finite(translation), where + ".translation",
                          "has a non-finite component");
        CAPILLARY_REQUIRE(std::isfinite(k.rotationDegrees), where + ".rotation_degrees",
                          fmt::format("must be finite, got {}", k.rotationDegrees));
        CAPILLARY_REQUIRE(
            finite(axis) && axis.length() > 0, where + ".rotation_axis",
            fmt::format("({}, {}, {}) must be nonzero and finite", axis[0], axis[1], axis[2]));
        if (i > 0) {
            const RigidKeyframe& p = keys[i - 1];
            CAPILLARY_REQUIRE(
                k.time > p.time, where + ".time",
                fmt::format("{} s is not after keyframes[{}]'s {} s (keyframe times must "
                            "strictly increase)",
                            k.time, i - 1, p.time));
            // About a common axis a step of a full turn or more is not a quaternion slerp.
            const V3 pa = toVdb(p.rotationAxis).unitSafe(), ka = axis.unitSafe();
            const double sameSense = pa.dot(ka);
            if (std::abs(std::abs(sameSense) - 1.0) < 1e-12) {
                const double step =
                    k.rotationDegrees - (sameSense > 0 ? 1 : -1) * p.rotationDegrees;
                CAPILLARY_REQUIRE(
                    std::abs(step) < 360.0, where + ".rotation_degrees",
                    fmt::format("turns {}° about the axis of keyframes[{}]: a step of a full "
                                "turn or more cannot be interpolated; add keyframes between",
                                step, i - 1));
            }
        }
        Pose pose;
        pose.time = k.time;
        pose.translation = translation;
        pose.rotation = Quat(axis.unitSafe(), k.rotationDegrees * M_PI / 180.0);
        poses_.push_back(pose);
    }
    for (const Pose& p : poses_) knots_.push_back(p.time);
    for (size_t i = 0; i + 1 < poses_.size(); ++i) {
        const Pose &a = poses_[i], &b = poses_[i + 1];
        const double arc = quatArc(a.rotation, b.rotation);
        CAPILLARY_REQUIRE(
            arc < M_PI - kFullTurnMargin,
            fmt::format("{}.keyframes[{}].rotation_degrees", name_, i + 1),
            fmt::format("the rotation from keyframes[{}] turns (nearly) a full turn, {:.4f}°, "
                        "which has no direction; add a keyframe between",
                        i, 2.0 * arc * 180.0 / M_PI));
        // The world angular velocity is constant over the interval (|ω| = 2Ω/Δt about
        // R_a·n), and turning about it keeps each point's distance from its axis: the
        // largest rotational speed is |ω| times the largest distance of a rest point
        // from the line through the pivot along n (body frame).
        const double dt = b.time - a.time;
        const double omega = 2.0 * arc / dt;
        const V3 n = relativeAxis(a.rotation, b.rotation);
        double radius = 0;
        for (const V3& x : rest_.points) {
            const V3 r = x - pivot_;
            radius = std::max(radius, (r - n * n.dot(r)).length());
        }
        intervalSpeed_.push_back((b.translation - a.translation).length() / dt + omega * radius);
    }
}

const TriangleMesh& ColliderMotion::mesh() const { return rest_; }

bool ColliderMotion::isStatic() const { return poses_.empty() && framePoints_.size() <= 1; }

std::vector<V3> ColliderMotion::pointsAt(double t) const {
    CAPILLARY_REQUIRE(std::isfinite(t), name_,
                      fmt::format("pointsAt: time must be finite, got {}", t));
    if (!poses_.empty()) return rigidPointsAt(t);
    if (framePoints_.size() > 1) return sequencePointsAt(t);
    return rest_.points;
}

std::vector<V3> ColliderMotion::sequencePointsAt(double t) const {
    const double s = t * source_.sequence.fps;  // frames since the first
    const size_t last = framePoints_.size() - 1;
    if (s <= 0) return framePoints_.front();
    if (s >= double(last)) return framePoints_.back();
    const size_t i = std::min(size_t(s), last - 1);
    const double w = s - double(i);
    const auto &a = framePoints_[i], &b = framePoints_[i + 1];
    std::vector<V3> p(a.size());
    for (size_t k = 0; k < a.size(); ++k) p[k] = a[k] + w * (b[k] - a[k]);
    return p;
}

std::vector<V3> ColliderMotion::rigidPointsAt(double t) const {
    // The pose at t: hold outside the keyframes, else lerp T and slerp R in its interval.
    Pose pose;
    if (t <= poses_.front().time) {
        pose = poses_.front();
    } else if (t >= poses_.back().time) {
        pose = poses_.back();
    } else {
        const auto it = std::upper_bound(poses_.begin(), poses_.end(), t,
                                         [](double time, const Pose& p) { return time < p.time; });
        const Pose &a = *(it - 1), &b = *it;
        const double w = (t - a.time) / (b.time - a.time);
        pose.translation = a.translation + w * (b.translation - a.translation);
        pose.rotation = openvdb::math::slerp(a.rotation, b.rotation, w);
    }
    std::vector<V3> p(rest_.points.size());
    for (size_t k = 0; k < p.size(); ++k)
        p[k] = rotate(pose.rotation, rest_.points[k] - pivot_) + pivot_ + pose.translation;
    return p;
}

TriangleMesh ColliderMotion::meshAt(double t) const {
    TriangleMesh m = rest_;
    m.points = pointsAt(t);
    return m;
}

double ColliderMotion::maxPointSpeed(double t0, double t1) const {
    CAPILLARY_REQUIRE(std::isfinite(t0) && std::isfinite(t1) && t0 <= t1, name_,
                      fmt::format("maxPointSpeed: needs finite t0 <= t1, got [{}, {}]", t0, t1));
    double v = 0;
    for (size_t i = 0; i < intervalSpeed_.size(); ++i) {
        const double a = knots_[i], b = knots_[i + 1];
        const bool overlaps = t0 < t1 ? (a < t1 && b > t0) : (a <= t0 && t0 <= b);
        if (overlaps) v = std::max(v, intervalSpeed_[i]);
    }
    return v;
}

}  // namespace capillary
