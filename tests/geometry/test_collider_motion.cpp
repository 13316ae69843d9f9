// Moving mesh colliders (geometry/collider_motion.h) and the solid velocity on the SDF
// band (MeshSdf::buildBand with point velocities, DESIGN stage 1). References and
// tolerances (issue 4):
//   * sequences: pointsAt between frames is the linear blend of the frames read back on
//     their own, to 1e-12 m (round-off of the time fraction; the motions are ~1 cm);
//     before/after the frames the first/last frame exactly; maxPointSpeed = max |Δx|·fps
//     of the overlapping frame intervals to 1e-9 relative;
//   * a translating sphere (a sequence, and rigid keyframes): band velocity = the
//     translation velocity u, |v − u| ≤ 1e-5 |u| at every active voxel (float storage is
//     6e-8), velocity active exactly on φ's active voxels (also fluid-locally, where it
//     equals the full band's exactly), φ unchanged by asking for it;
//   * a rigid rotation ω about a pivot: the forward difference over dt at a closest point
//     y − pivot = r is [sin δ (â × r) + (1 − cos δ) r⊥]/dt, δ = |ω| dt, which differs from
//     ω × r by ½|ω|²|r⊥|dt (1 + O(δ)): asserted |v − ω × r| ≤ ½|ω|²|r⊥|dt(1 + δ) + 1e-6|ω × r|,
//     and v equal to the discrete formula to 1e-5 relative; the grids are the same with
//     one thread and with all;
//   * slerp keyframes: 90° poses (and the slerp midpoint between rotations about z and
//     x: 70.53° about (1, 0, 1)/√2) to 1e-12 m, against Rodrigues' formula; keyframe
//     degrees are interpolated as written (0° → 270° passes 135°); maxPointSpeed for a
//     pure rotation = |ω|·(largest distance of a point from the axis) to 1e-9 relative,
//     ≥ every sampled speed (chords over 1/2000 of the motion) and within 1e-6 of the
//     largest; with translation too it is ≥ every sampled speed;
//   * errors (capillary::Error, exact substrings): topology change (point count,
//     triangles, zero-area removal) and a missing frame name the file and the frame;
//     non-increasing keyframe times and a zero axis name the keyframe; a pattern without
//     exactly one integer field names the pattern.
#include "capillary/core/error.h"
#include "capillary/geometry/collider_motion.h"
#include "capillary/geometry/mesh_sdf.h"
#include "mesh_test_util.h"

#include <tbb/global_control.h>

#include <cmath>

using capillary::ColliderMotion;
using capillary::Error;
using capillary::MeshSource;
using capillary::RigidKeyframe;
using meshtest::Vec3d;

namespace {

const std::string kName = "colliders[0].mesh";

using meshtest::errorOf;

#define EXPECT_HAS(msg, part) \
    EXPECT_NE((msg).find(part), std::string::npos) << "missing \"" << (part) << "\""

struct Ball {
    std::vector<Vec3d> v;
    std::vector<meshtest::Tri> f;
};

Ball ball(int levels, double r, const Vec3d& c) {
    Ball b;
    meshtest::icosphere(levels, r, c, b.v, b.f);
    return b;
}

std::vector<Vec3d> translated(const std::vector<Vec3d>& v, const Vec3d& d) {
    std::vector<Vec3d> w = v;
    for (auto& x : w) x += d;
    return w;
}

MeshSource sequenceSource(const std::string& pattern, int first, int last, double fps) {
    MeshSource s;
    s.file = pattern;
    s.isSequence = true;
    s.sequence = {first, last, fps};
    return s;
}

RigidKeyframe key(double t, const Vec3d& translation, const Vec3d& axis, double degrees) {
    RigidKeyframe k;
    k.time = t;
    k.translation = {translation[0], translation[1], translation[2]};
    k.rotationAxis = {axis[0], axis[1], axis[2]};
    k.rotationDegrees = degrees;
    return k;
}

double maxDistance(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b) {
    double d = 0;
    for (size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).length());
    return d;
}

std::vector<Vec3d> blend(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b, double w) {
    std::vector<Vec3d> p(a.size());
    for (size_t i = 0; i < a.size(); ++i) p[i] = (1 - w) * a[i] + w * b[i];
    return p;
}

// Rodrigues: v rotated by `degrees` about the unit axis a (right-handed).
Vec3d rodrigues(const Vec3d& axis, double degrees, const Vec3d& v) {
    const Vec3d a = axis.unitSafe();
    const double th = degrees * M_PI / 180.0;
    return v * std::cos(th) + a.cross(v) * std::sin(th) + a * a.dot(v) * (1 - std::cos(th));
}

std::vector<Vec3d> rigidPose(const std::vector<Vec3d>& rest, const Vec3d& pivot, const Vec3d& axis,
                             double degrees, const Vec3d& translation) {
    std::vector<Vec3d> p(rest.size());
    for (size_t i = 0; i < rest.size(); ++i)
        p[i] = rodrigues(axis, degrees, rest[i] - pivot) + pivot + translation;
    return p;
}

// Point velocities forward-differenced over [t, t + dt], as the simulation's stage 1.
std::vector<Vec3d> forwardVelocity(const ColliderMotion& m, double t, double dt) {
    const auto p0 = m.pointsAt(t), p1 = m.pointsAt(t + dt);
    std::vector<Vec3d> v(p0.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = (p1[i] - p0[i]) / dt;
    return v;
}

struct MovingBand {
    std::unique_ptr<capillary::MeshSdf> sdf;
    openvdb::FloatGrid::Ptr phi;
    openvdb::Vec3fGrid::Ptr velocity;
    capillary::BandStats stats;
};

MovingBand movingBand(const ColliderMotion& m, double t, double dt,
                      const openvdb::math::Transform& xform) {
    MovingBand b;
    b.sdf = std::make_unique<capillary::MeshSdf>(m.meshAt(t + dt));
    const auto pv = forwardVelocity(m, t, dt);
    capillary::SurfaceFields f;
    f.pointVelocity = &pv;
    b.phi = b.sdf->buildBand(xform, 3.0, nullptr, &b.stats, &f);
    b.velocity = f.velocity;
    return b;
}

// The velocity grid is on φ's transform and active exactly where φ is.
void expectSameActiveVoxels(const MovingBand& b) {
    ASSERT_TRUE(b.velocity);
    EXPECT_TRUE(b.velocity->transform() == b.phi->transform());
    EXPECT_EQ(b.velocity->background(), openvdb::Vec3f(0.0f));
    EXPECT_EQ(b.velocity->activeVoxelCount(), b.phi->activeVoxelCount());
    EXPECT_TRUE(b.velocity->tree().hasSameTopology(b.phi->tree()));
    auto vacc = b.velocity->getConstAccessor();
    int64_t mismatched = 0;
    for (auto it = b.phi->cbeginValueOn(); it; ++it) mismatched += !vacc.isValueOn(it.getCoord());
    EXPECT_EQ(mismatched, 0);
}

}  // namespace

TEST(ColliderMotion, StaticMeshIsTheLoadedMesh) {
    const Ball b = ball(1, 0.05, Vec3d(0.1, 0, 0));
    MeshSource s;
    s.file = meshtest::writeOff("motion-static.off", b.v, b.f);
    s.scale = 2;
    s.offset = {0, 1, 0};
    const ColliderMotion m(s, kName);
    const auto ref = capillary::loadTriangleMesh(s.file, 2, Vec3d(0, 1, 0));
    EXPECT_TRUE(m.isStatic());
    EXPECT_EQ(m.pointsAt(3.7), ref.points);
    EXPECT_EQ(m.meshAt(-1).triangles, ref.triangles);
    EXPECT_EQ(m.maxPointSpeed(0, 10), 0.0);
}

TEST(ColliderMotion, SequencePointsAreLinearBetweenFramesAndHoldOutside) {
    const double fps = 24;
    const Ball b = ball(2, 0.05, Vec3d(0.01, 0.02, 0.03));
    const std::vector<Vec3d> d{
        {0, 0, 0}, {0.01, 0, 0}, {0.01, 0.02, -0.005}};  // frame displacements, m
    for (const std::string ext : {"obj", "off"}) {
        const std::string pattern = meshtest::writeSequence(
            "motion-linear." + ext + ".%04d." + ext, 7,
            {translated(b.v, d[0]), translated(b.v, d[1]), translated(b.v, d[2])}, b.f);
        const ColliderMotion m(sequenceSource(pattern, 7, 9, fps), kName);
        std::vector<std::vector<Vec3d>> F;
        for (int k = 7; k <= 9; ++k)
            F.push_back(capillary::loadTriangleMesh(meshtest::frameName(pattern, k)).points);
        EXPECT_FALSE(m.isStatic());
        EXPECT_EQ(m.mesh().points, F[0]);
        const double e1 = maxDistance(m.pointsAt(0.5 / fps), blend(F[0], F[1], 0.5));
        const double e2 = maxDistance(m.pointsAt(1.25 / fps), blend(F[1], F[2], 0.25));
        const double e3 = maxDistance(m.pointsAt(1.0 / fps), F[1]);
        std::printf("  %s: |pointsAt - linear blend| at 0.5, 1.25, 1 frames: %.3g %.3g %.3g m\n",
                    ext.c_str(), e1, e2, e3);
        EXPECT_LE(e1, 1e-12);
        EXPECT_LE(e2, 1e-12);
        EXPECT_LE(e3, 1e-12);
        EXPECT_EQ(m.pointsAt(-1.0), F[0]);
        EXPECT_EQ(m.pointsAt(10.0), F[2]);
        EXPECT_EQ(m.meshAt(0.3 / fps).points, m.pointsAt(0.3 / fps));
        EXPECT_EQ(m.meshAt(0.3 / fps).triangles, m.mesh().triangles);
        // Exact speeds: |Δx| per frame interval times fps.
        const double v01 = d[1].length() * fps, v12 = (d[2] - d[1]).length() * fps;
        std::printf(
            "  %s: maxPointSpeed frame 0-1 %.12g (exact %.12g), 0-2 %.12g (exact %.12g) m/s\n",
            ext.c_str(), m.maxPointSpeed(0, 0.5 / fps), v01, m.maxPointSpeed(0, 2 / fps),
            std::max(v01, v12));
        EXPECT_NEAR(m.maxPointSpeed(0, 0.5 / fps), v01, 1e-9 * v01);
        EXPECT_NEAR(m.maxPointSpeed(0.2 / fps, 0.2 / fps), v01, 1e-9 * v01);
        EXPECT_NEAR(m.maxPointSpeed(1.5 / fps, 1.7 / fps), v12, 1e-9 * v12);
        EXPECT_NEAR(m.maxPointSpeed(0, 2 / fps), std::max(v01, v12), 1e-9 * v12);
        EXPECT_EQ(m.maxPointSpeed(2 / fps, 5), 0.0);
        EXPECT_EQ(m.maxPointSpeed(-2, 0), 0.0);
    }
}

TEST(ColliderMotion, BandVelocityOfTranslatingSphereIsTheTranslationVelocity) {
    openvdb::initialize();
    const double fps = 24, dx = 1e-3, dt = 1.0 / 240;
    const Vec3d u(0.3, -0.2, 0.1);  // m/s
    const Ball b = ball(3, 0.03, Vec3d(0.0011, -0.0023, 0.0007));
    auto xform = openvdb::math::Transform::createLinearTransform(dx);

    const std::string pattern = meshtest::writeSequence(
        "motion-translate.%02d.off", 0,
        {translated(b.v, u * 0.0), translated(b.v, u * (1 / fps)), translated(b.v, u * (2 / fps))},
        b.f);
    MeshSource rigid;
    rigid.file = meshtest::frameName(pattern, 0);
    rigid.keyframes = {key(0, Vec3d(0.0), Vec3d(0, 0, 1), 0), key(1, u, Vec3d(0, 0, 1), 0)};
    const ColliderMotion sequence(sequenceSource(pattern, 0, 2, fps), kName), keyed(rigid, kName);

    for (const ColliderMotion* m : {&sequence, &keyed}) {
        const double t = 0.3 / fps;
        const MovingBand band = movingBand(*m, t, dt, *xform);
        expectSameActiveVoxels(band);
        // Asking for the velocity leaves φ as it was.
        const auto plain = band.sdf->buildBand(*xform, 3.0);
        int64_t differ = 0;
        auto pacc = plain->getConstAccessor();
        for (auto it = band.phi->cbeginValueOn(); it; ++it)
            differ += pacc.getValue(it.getCoord()) != *it;
        EXPECT_EQ(differ, 0);
        EXPECT_EQ(plain->activeVoxelCount(), band.phi->activeVoxelCount());

        double maxRel = 0;
        for (auto it = band.velocity->cbeginValueOn(); it; ++it)
            maxRel = std::max(maxRel, (Vec3d(*it) - u).length() / u.length());
        std::printf("  %s: %lld active voxels, max |v - u| / |u| = %.3g (tolerance 1e-5), %.3f s\n",
                    m == &sequence ? "sequence" : "keyframes", (long long)band.stats.activeVoxels,
                    maxRel, band.stats.seconds);
        EXPECT_GT(band.stats.activeVoxels, 50000);
        EXPECT_LE(maxRel, 1e-5);

        // Fluid-locally (a mask near one side): velocity active exactly where φ is, and
        // equal to the full band's there.
        auto where = openvdb::MaskGrid::create();
        where->setTransform(xform->copy());
        where->tree().denseFill(
            openvdb::CoordBBox(openvdb::Coord(25, -5, -5), openvdb::Coord(35, 5, 5)), true, true);
        MovingBand local;
        const auto pv = forwardVelocity(*m, t, dt);
        capillary::SurfaceFields f;
        f.pointVelocity = &pv;
        local.phi = band.sdf->buildBand(*xform, 3.0, where.get(), &local.stats, &f);
        local.velocity = f.velocity;
        expectSameActiveVoxels(local);
        auto vacc = band.velocity->getConstAccessor();
        int64_t localDiffer = 0;
        for (auto it = local.velocity->cbeginValueOn(); it; ++it)
            localDiffer += vacc.getValue(it.getCoord()) != *it;
        EXPECT_GT(local.stats.activeVoxels, 0);
        EXPECT_LT(local.stats.activeVoxels, band.stats.activeVoxels / 10);
        EXPECT_EQ(localDiffer, 0);
    }
}

TEST(ColliderMotion, BandVelocityOfRotatingSphereIsOmegaCrossR) {
    openvdb::initialize();
    const double dx = 1e-3, dt = 1.0 / 240, t = 0.4;
    const Vec3d axis = Vec3d(1, 2, 2) / 3.0, pivot(0.002, -0.001, 0.0005);
    const Vec3d omega = axis * (M_PI / 2);               // 90° in 1 s
    const Ball b = ball(3, 0.03, Vec3d(0.03, 0.01, 0));  // orbits the pivot
    MeshSource s;
    s.file = meshtest::writeOff("motion-rotate.off", b.v, b.f);
    s.pivot = {pivot[0], pivot[1], pivot[2]};
    s.keyframes = {key(0, Vec3d(0.0), axis, 0), key(1, Vec3d(0.0), axis, 90)};
    const ColliderMotion m(s, kName);
    auto xform = openvdb::math::Transform::createLinearTransform(dx);
    const MovingBand band = movingBand(m, t, dt, *xform);
    expectSameActiveVoxels(band);

    const double w = omega.length(), delta = w * dt;
    double maxErr = 0, maxRatio = 0, maxDiscrete = 0, maxExpected = 0;
    for (auto it = band.velocity->cbeginValueOn(); it; ++it) {
        const capillary::ClosestPoint c =
            band.sdf->closestPoint(xform->indexToWorld(it.getCoord()));
        const Vec3d r = c.point - pivot, rPerp = r - axis * axis.dot(r);
        const Vec3d exact = omega.cross(r);
        const Vec3d discrete =
            (std::sin(delta) * axis.cross(r) + (1 - std::cos(delta)) * rPerp) / dt;
        const Vec3d v(*it);
        const double err = (v - exact).length();
        const double bound =
            0.5 * w * w * rPerp.length() * dt * (1 + delta) + 1e-6 * exact.length();
        maxErr = std::max(maxErr, err);
        maxRatio = std::max(maxRatio, err / bound);
        maxExpected = std::max(maxExpected, 0.5 * w * w * rPerp.length() * dt);
        maxDiscrete = std::max(maxDiscrete, (v - discrete).length() / discrete.length());
    }
    std::printf(
        "  rotation |w| = %.4f rad/s, dt = %.4g s: %lld active voxels; max |v - w x r| = %.3g m/s "
        "(forward-difference term 0.5 |w|^2 |r_perp| dt up to %.3g), max error / bound = %.4f; "
        "max |v - discrete| / |discrete| = %.3g (tolerance 1e-5)\n",
        w, dt, (long long)band.stats.activeVoxels, maxErr, maxExpected, maxRatio, maxDiscrete);
    EXPECT_LE(maxRatio, 1.0);
    EXPECT_LE(maxDiscrete, 1e-5);

    // The same grids with one thread.
    openvdb::FloatGrid::Ptr phi1;
    openvdb::Vec3fGrid::Ptr vel1;
    {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        const auto pv = forwardVelocity(m, t, dt);
        capillary::SurfaceFields f;
        f.pointVelocity = &pv;
        phi1 = band.sdf->buildBand(*xform, 3.0, nullptr, nullptr, &f);
        vel1 = f.velocity;
    }
    EXPECT_TRUE(vel1->tree().hasSameTopology(band.velocity->tree()));
    int64_t differ = 0;
    auto acc1 = vel1->getConstAccessor();
    for (auto it = band.velocity->cbeginValueOn(); it; ++it)
        differ += acc1.getValue(it.getCoord()) != *it;
    EXPECT_EQ(differ, 0);
}

TEST(ColliderMotion, SlerpKeyframesHitTheExpectedPoses) {
    const Ball b = ball(0, 0.05, Vec3d(0.02, 0, 0));
    const Vec3d pivot(0.1, 0.2, 0.3), z(0, 0, 1), x(1, 0, 0);
    MeshSource s;
    s.file = meshtest::writeOff("motion-slerp.off", b.v, b.f);
    s.pivot = {pivot[0], pivot[1], pivot[2]};
    s.keyframes = {key(0, Vec3d(0.0), z, 0), key(1, Vec3d(0.1, 0, 0), z, 90),
                   key(3, Vec3d(0.1, 0, 0.2), x, 90)};
    const ColliderMotion m(s, kName);
    const auto& rest = m.mesh().points;
    EXPECT_FALSE(m.isStatic());

    const double e90 = maxDistance(m.pointsAt(1), rigidPose(rest, pivot, z, 90, Vec3d(0.1, 0, 0)));
    const double e45 =
        maxDistance(m.pointsAt(0.5), rigidPose(rest, pivot, z, 45, Vec3d(0.05, 0, 0)));
    const double ex90 =
        maxDistance(m.pointsAt(3), rigidPose(rest, pivot, x, 90, Vec3d(0.1, 0, 0.2)));
    // Halfway from 90° about z to 90° about x: 2·acos(√(2/3)) = 70.53° about (1, 0, 1)/√2.
    const double midDegrees = 2 * std::acos(std::sqrt(2.0 / 3.0)) * 180 / M_PI;
    const double eMid = maxDistance(
        m.pointsAt(2), rigidPose(rest, pivot, Vec3d(1, 0, 1), midDegrees, Vec3d(0.1, 0, 0.1)));
    std::printf(
        "  pose errors: 90 deg about z %.3g m, 45 deg %.3g m, 90 deg about x %.3g m, slerp "
        "midpoint "
        "(%.4f deg about (1,0,1)) %.3g m\n",
        e90, e45, ex90, midDegrees, eMid);
    EXPECT_LE(e90, 1e-12);
    EXPECT_LE(e45, 1e-12);
    EXPECT_LE(ex90, 1e-12);
    EXPECT_LE(eMid, 1e-12);
    EXPECT_LE(maxDistance(m.pointsAt(-5), rest), 1e-15);  // hold the first keyframe (identity)
    EXPECT_LE(maxDistance(m.pointsAt(10), m.pointsAt(3)), 0.0);
    // Sanity of the convention: (1, 0, 0) about z by 90° is (0, 1, 0).
    EXPECT_LE((rodrigues(z, 90, x) - Vec3d(0, 1, 0)).length(), 1e-15);

    // Degrees as written: 0° → 270° about z passes 135°, not −45°.
    MeshSource w = s;
    w.keyframes = {key(0, Vec3d(0.0), z, 0), key(1, Vec3d(0.0), z, 270)};
    const ColliderMotion turn(w, kName);
    const double e135 = maxDistance(turn.pointsAt(0.5), rigidPose(rest, pivot, z, 135, Vec3d(0.0)));
    EXPECT_LE(e135, 1e-12);

    // Speed: a pure rotation's is |ω|·(largest distance from the axis), and no sampled
    // speed exceeds a bound.
    double radius = 0;
    for (const auto& p : rest)
        radius = std::max(radius, Vec3d(p[0] - pivot[0], p[1] - pivot[1], 0).length());
    const double expected = 1.5 * M_PI * radius;
    EXPECT_NEAR(turn.maxPointSpeed(0.2, 0.3), expected, 1e-9 * expected);
    double sampledTurn = 0, sampledMoving = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
        const double t0 = 3.0 * i / n, t1 = 3.0 * (i + 1) / n;
        sampledTurn =
            std::max(sampledTurn,
                     maxDistance(turn.pointsAt(t0 / 3), turn.pointsAt(t1 / 3)) / ((t1 - t0) / 3));
        sampledMoving =
            std::max(sampledMoving, maxDistance(m.pointsAt(t0), m.pointsAt(t1)) / (t1 - t0));
    }
    std::printf(
        "  maxPointSpeed: pure rotation %.6g m/s (sampled %.6g), keyframes 0-3 s %.6g (sampled "
        "%.6g)\n",
        turn.maxPointSpeed(0, 1), sampledTurn, m.maxPointSpeed(0, 3), sampledMoving);
    EXPECT_GE(turn.maxPointSpeed(0, 1), sampledTurn);
    EXPECT_GE(sampledTurn, (1 - 1e-6) * turn.maxPointSpeed(0, 1));  // chord / arc = 1 − O(δ²)
    EXPECT_GE(m.maxPointSpeed(0, 3), sampledMoving);
    // A pure rotation between keyframes about different axes (z to x): the slerp turns
    // about one fixed axis, and the bound is again the largest sampled speed.
    MeshSource tiltSource = s;
    tiltSource.keyframes = {key(0, Vec3d(0.0), z, 90), key(1, Vec3d(0.0), x, 90)};
    const ColliderMotion tilt(tiltSource, kName);
    double sampledTilt = 0;
    for (int i = 0; i < n; ++i)
        sampledTilt = std::max(
            sampledTilt,
            maxDistance(tilt.pointsAt(double(i) / n), tilt.pointsAt(double(i + 1) / n)) * n);
    std::printf("  maxPointSpeed: z to x slerp %.9g m/s (sampled %.9g)\n", tilt.maxPointSpeed(0, 1),
                sampledTilt);
    EXPECT_GE(tilt.maxPointSpeed(0, 1), sampledTilt);
    EXPECT_GE(sampledTilt, (1 - 1e-6) * tilt.maxPointSpeed(0, 1));
    EXPECT_EQ(m.maxPointSpeed(3, 4), 0.0);
}

TEST(ColliderMotion, TopologyChangesAndMissingFramesAreErrorsNamingFileAndFrame) {
    const Ball b = ball(1, 0.05, Vec3d(0.0));
    const std::vector<Vec3d> moved = translated(b.v, Vec3d(0.001, 0, 0));

    // A frame with one more point.
    {
        std::vector<Vec3d> extra = moved;
        extra.push_back(Vec3d(1, 1, 1));
        const std::string p =
            meshtest::writeSequence("motion-points.%d.off", 0, {b.v, extra, moved}, b.f);
        const std::string msg =
            errorOf([&] { ColliderMotion(sequenceSource(p, 0, 2, 24), kName); });
        EXPECT_HAS(msg, kName);
        EXPECT_HAS(msg, meshtest::frameName(p, 1) + " (frame 1)");
        EXPECT_HAS(msg, "43 points, the first frame has 42");
    }
    // A frame with an edge flipped: same points, different triangles.
    {
        std::vector<meshtest::Tri> flipped = b.f;
        const auto t0 = flipped[0];  // (a, b, c); find (b, a, d) in some rotation
        const uint32_t a = t0[0], bb = t0[1], c = t0[2];
        size_t j = 0;
        uint32_t d = 0;
        for (size_t i = 1; i < flipped.size(); ++i)
            for (int k = 0; k < 3; ++k)
                if (flipped[i][k] == bb && flipped[i][(k + 1) % 3] == a) {
                    j = i;
                    d = flipped[i][(k + 2) % 3];
                }
        ASSERT_GT(j, 0u);
        flipped[0] = {a, d, c};
        flipped[j] = {d, bb, c};
        const std::string p = meshtest::writeSequence("motion-flip.%d.off", 0, {b.v, moved}, b.f);
        meshtest::writeOff(meshtest::frameName("motion-flip.%d.off", 2), moved, flipped);
        const std::string msg =
            errorOf([&] { ColliderMotion(sequenceSource(p, 0, 2, 24), kName); });
        EXPECT_HAS(msg, meshtest::frameName(p, 2) + " (frame 2)");
        EXPECT_HAS(msg, "triangle 0 ");
        EXPECT_HAS(msg, "the first frame's is");
    }
    // A frame where a face degenerates: loadTriangleMesh removes it, the lists differ.
    {
        std::vector<Vec3d> flat = moved;
        const auto t0 = b.f[0];
        flat[t0[0]] = 0.5 * (flat[t0[1]] + flat[t0[2]]);
        const std::string p = meshtest::writeSequence("motion-flat.%d.off", 0, {b.v, flat}, b.f);
        const std::string msg =
            errorOf([&] { ColliderMotion(sequenceSource(p, 0, 1, 24), kName); });
        EXPECT_HAS(msg, meshtest::frameName(p, 1) + " (frame 1)");
        EXPECT_HAS(msg, "79 triangles, the first frame has 80");
        EXPECT_HAS(msg, "zero-area face removal differs");
    }
    // A missing frame.
    {
        const std::string p =
            meshtest::writeSequence("motion-missing.%03d.off", 4, {b.v, moved}, b.f);
        std::filesystem::remove(meshtest::frameName(p, 6));
        const std::string msg =
            errorOf([&] { ColliderMotion(sequenceSource(p, 4, 6, 24), kName); });
        EXPECT_HAS(msg, kName);
        EXPECT_HAS(msg, meshtest::frameName(p, 6) + " (frame 6)");
        EXPECT_HAS(msg, "no such file");
    }
}

TEST(ColliderMotion, BadKeyframesAndPatternsAreErrors) {
    const Ball b = ball(0, 0.05, Vec3d(0.0));
    MeshSource s;
    s.file = meshtest::writeOff("motion-keys.off", b.v, b.f);
    const Vec3d z(0, 0, 1);

    s.keyframes = {key(0, Vec3d(0.0), z, 0), key(1, Vec3d(0.0), z, 10), key(1, Vec3d(0.0), z, 20)};
    std::string msg = errorOf([&] { ColliderMotion(s, kName); });
    EXPECT_HAS(msg, kName + ".keyframes[2]");
    EXPECT_HAS(msg, "strictly increase");
    s.keyframes = {key(0, Vec3d(0.0), z, 0), key(2, Vec3d(0.0), z, 10), key(1, Vec3d(0.0), z, 20)};
    EXPECT_HAS(errorOf([&] { ColliderMotion(s, kName); }), kName + ".keyframes[2]");
    s.keyframes = {key(0, Vec3d(0.0), z, 0), key(1, Vec3d(0.0), Vec3d(0.0), 10)};
    msg = errorOf([&] { ColliderMotion(s, kName); });
    EXPECT_HAS(msg, kName + ".keyframes[1]");
    EXPECT_HAS(msg, "axis");
    s.keyframes = {key(0, Vec3d(0.0), z, 0), key(1, Vec3d(0.0), z, 360)};
    EXPECT_HAS(errorOf([&] { ColliderMotion(s, kName); }), kName + ".keyframes[1]");
    s.keyframes = {key(0, Vec3d(0.0), z, 0), key(1, Vec3d(0.0), -z, -400)};  // 400° about z
    EXPECT_HAS(errorOf([&] { ColliderMotion(s, kName); }), "full turn");

    // Patterns: exactly one integer field.
    const std::string p = meshtest::writeSequence("motion-pattern.%d.off", 0, {b.v, b.v}, b.f);
    for (const std::string bad : {"motion-pattern.off", "motion.%d.%d.off", "motion.%s.off",
                                  "motion.%ld.off", "motion.%"}) {
        msg = errorOf([&] { ColliderMotion(sequenceSource(bad, 0, 1, 24), kName); });
        EXPECT_HAS(msg, kName);
        EXPECT_HAS(msg, "\"" + bad + "\"");
    }
    EXPECT_HAS(
        errorOf([&] { ColliderMotion(sequenceSource("motion-pattern.off", 0, 1, 24), kName); }),
        "0 integer fields");
    EXPECT_HAS(errorOf([&] { ColliderMotion(sequenceSource(p, 1, 0, 24), kName); }),
               "before the first");
    EXPECT_HAS(errorOf([&] { ColliderMotion(sequenceSource(p, 0, 1, 0), kName); }), "fps");
    MeshSource both = sequenceSource(p, 0, 1, 24);
    both.keyframes = {key(0, Vec3d(0.0), z, 0)};
    EXPECT_HAS(errorOf([&] { ColliderMotion(both, kName); }), "cannot also have rigid keyframes");
    // "%%" is a literal percent, not a field.
    const std::string percent = meshtest::writeSequence("motion-100%%.%d.off", 0, {b.v, b.v}, b.f);
    EXPECT_TRUE(std::filesystem::exists(meshtest::tempPath("motion-100%.1.off")));
    EXPECT_NO_THROW(ColliderMotion(sequenceSource(percent, 0, 1, 24), kName));
}
