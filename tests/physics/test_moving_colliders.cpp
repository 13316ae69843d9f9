// Moving mesh colliders (issue 4): forward-differenced solid velocities carry fluid with
// the solid, and particles never end a substep inside it.
//
// 1. Galilean invariance: a puddle in a tray (five box meshes moved by the same rigid
//    keyframes) translating at U = 0.5 m/s, the water starting with the tray's
//    velocity, is a pool at rest in the tray's frame. After 0.5 s every particle's
//    speed relative to the tray stays below 1% of U (the issue's bound), the rms below
//    0.5% and the mean velocity within 0.5% of U. It holds through the free-slip ghost
//    inside the solids: a linear continuation there lets the cell in the floor–wall edge
//    amplify its own error transfer by transfer (docs/method-notes.md, "Solid faces: the
//    free-slip ghost").
// 2. The same tray accelerating from rest at a = 2 m/s²: the water is carried (its mean
//    velocity within 5% of the tray's a·t after 0.5 s — the slosh the start excites is
//    what remains, measured and printed) with no particle inside a solid after any
//    substep.
// 3. A thin plate, 2 voxels thick and taller than the tank, sweeping through a pool at
//    2 m/s: no particle ends a substep inside the plate, and the number behind it never
//    grows (none leaks through), while the plate never moves more than cfl voxels in a
//    substep (the time step counts the collider's speed).
#include "box_mesh.h"
#include "physics_util.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

using namespace capillary;

namespace {

using test::writeBoxMeshFile;

std::string meshCollider(const std::string& file, const std::string& keyframes) {
    return "  - mesh:\n      file: " + file + "\n      keyframes:\n" + keyframes;
}

// Keyframes every `step` seconds of x(t) = x0 + v0 t + ½ a t² (exact for a = 0 with two).
std::string translationKeyframes(double v0, double a, double end, double step) {
    std::string k;
    for (double t = 0; t <= end + 1e-12; t += step)
        k += fmt::format("        - {{time: {:.6f}, translation: [{:.9f}, 0, 0]}}\n", t,
                         v0 * t + 0.5 * a * t * t);
    return k;
}

// A tray: a floor plate and four walls, the water 20 × 5 × 8 voxels in x ∈ [0, 20] mm,
// y ∈ [5, 10] mm, z ∈ [0, 8] mm, clear of the domain walls (whose tangential velocity
// ghost is zero: README, limitations).
std::string trayScene(double v0, double a, double end) {
    const std::string k = a == 0 ? translationKeyframes(v0, 0, end, end)
                                 : translationKeyframes(v0, a, end, 1.0 / 480);
    const std::string floor =
        writeBoxMeshFile("tray-floor.off", {-0.004, 0.002, -0.003}, {0.024, 0.005, 0.011});
    const std::string left =
        writeBoxMeshFile("tray-left.off", {-0.004, 0.002, -0.003}, {0.0, 0.014, 0.011});
    const std::string right =
        writeBoxMeshFile("tray-right.off", {0.020, 0.002, -0.003}, {0.024, 0.014, 0.011});
    const std::string back =
        writeBoxMeshFile("tray-back.off", {-0.004, 0.002, -0.003}, {0.024, 0.014, 0.0});
    const std::string front =
        writeBoxMeshFile("tray-front.off", {-0.004, 0.002, 0.008}, {0.024, 0.014, 0.011});
    return fmt::format(R"(
domain: {{min: [-0.01, 0, -0.005], max: [0.29, 0.02, 0.013], dx: 0.001}}
time: {{end: {}, fps: 24}}
fluid:
  bodies:
    - box: {{min: [0, 0.005, 0], max: [0.02, 0.010, 0.008], velocity: [{}, 0, 0]}}
colliders:
)",
                       end, v0) +
           meshCollider(floor, k) + meshCollider(left, k) + meshCollider(right, k) +
           meshCollider(back, k) + meshCollider(front, k);
}

struct Carried {
    double maxRelativeSpeed = 0;  // over particles, at the end
    double rmsRelativeSpeed = 0;  // over particles, at the end
    double meanVelocity = 0;      // x, over particles, at the end
    size_t inside = 0;            // particles inside a solid after any substep
    int substeps = 0;
};

Carried runTray(double v0, double a, double end, double cfl) {
    Simulation sim(test::sceneFrom(trayScene(v0, a, end), {"solver.cfl=" + std::to_string(cfl)}));
    Carried c;
    test::runUntil(sim, end, [&](const SubstepStats&) {
        ++c.substeps;
        for (const auto& x : sim.particles().position)
            if (sim.solids().phi(openvdb::Vec3d(x)) < 0) ++c.inside;
    });
    const openvdb::Vec3d tray(v0 + a * end, 0, 0);
    for (const auto& v : sim.particles().velocity) {
        c.maxRelativeSpeed = std::max(c.maxRelativeSpeed, (openvdb::Vec3d(v) - tray).length());
        c.rmsRelativeSpeed += (openvdb::Vec3d(v) - tray).lengthSqr();
        c.meanVelocity += v[0];
    }
    c.meanVelocity /= double(sim.particles().size());
    c.rmsRelativeSpeed = std::sqrt(c.rmsRelativeSpeed / double(sim.particles().size()));
    return c;
}

}  // namespace

TEST(MovingCollider, TranslatingTrayCarriesPuddleAtRest) {
    // cfl 0.5: at 1 the tray crosses most of a voxel per substep and the puddle's noise
    // grows several times (measured with the first, three-walled tray: rms 2.9 cm/s at
    // cfl 1, 4.2 mm/s at 0.5).
    const double U = 0.5, end = 0.5, cfl = 0.5;
    const Carried rest = runTray(0, 0, end, cfl), moving = runTray(U, 0, end, cfl);
    std::printf("tray at rest, %.1f s, %d substeps: speed max %.3g m/s, rms %.3g m/s\n", end,
                rest.substeps, rest.maxRelativeSpeed, rest.rmsRelativeSpeed);
    std::printf(
        "tray at %.2f m/s, %.1f s, %d substeps: speed relative to the tray max %.3g m/s (%.2f%% of "
        "U), "
        "rms %.3g m/s (%.2f%% of U), mean u %.5f m/s, %zu particle-substeps inside a solid\n",
        U, end, moving.substeps, moving.maxRelativeSpeed, 100 * moving.maxRelativeSpeed / U,
        moving.rmsRelativeSpeed, 100 * moving.rmsRelativeSpeed / U, moving.meanVelocity,
        moving.inside);
    // The issue's bound: every particle's speed relative to the tray under 1% of U after
    // 0.5 s. Measured 2026-12-17: max 0.87%, rms 0.18% of U (0.76%, 0.14% at rest). With
    // the linear continuation of the velocity into the solids that the free-slip ghost
    // replaced (sim/velocity_extrapolation.h) it was max 17.7%, rms 1.69%: the concave
    // edge of floor and front wall amplified the correction's noise transfer by transfer.
    EXPECT_LT(moving.maxRelativeSpeed, 0.01 * U);
    EXPECT_LT(moving.rmsRelativeSpeed, 0.005 * U);
    EXPECT_NEAR(moving.meanVelocity, U, 0.005 * U);
    EXPECT_LT(rest.rmsRelativeSpeed, 0.005 * U);
    EXPECT_EQ(moving.inside, 0u);
}

TEST(MovingCollider, AcceleratingTrayCarriesPuddleWithNoParticleInside) {
    const double a = 2.0, end = 0.5;
    const Carried c = runTray(0, a, end, 1.0);
    std::printf(
        "tray accelerating at %.1f m/s^2 for %.1f s (%d substeps): mean u %.4f m/s vs tray %.4f "
        "(%.2f%%), max relative speed %.3g m/s, %zu particle-substeps inside a solid\n",
        a, end, c.substeps, c.meanVelocity, a * end, 100 * (c.meanVelocity / (a * end) - 1),
        c.maxRelativeSpeed, c.inside);
    EXPECT_NEAR(c.meanVelocity, a * end, 0.05 * a * end);
    EXPECT_EQ(c.inside, 0u);
}

TEST(MovingCollider, ThinPlateSweepsThroughPoolWithoutLeaking) {
    const double dx = 0.001, speed = 2.0, end = 0.015, x0 = 0.02;
    // The plate reaches through the domain's ceiling, so water can pass it only through
    // it; removal by reseeding is off (max 64 per cell), so the particles behind the
    // plate can only grow by a leak.
    const std::string plate =
        writeBoxMeshFile("plate.off", {x0 - dx, -0.005, -0.002}, {x0 + dx, 0.07, 0.010});
    const std::string yaml = fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.08, 0.06, 0.008], dx: {}}}
time: {{end: {}, fps: 240}}
fluid:
  bodies:
    - box: {{min: [0, 0, 0], max: [0.08, 0.010, 0.008]}}
solver: {{max_particles_per_cell: 64}}
colliders:
)",
                                         dx, end) +
                             meshCollider(plate, translationKeyframes(speed, 0, end, end));
    Simulation sim(test::sceneFrom(yaml));
    const auto& P = sim.particles();
    auto behind = [&](double t) {
        size_t n = 0;
        for (const auto& x : P.position) n += x[0] < x0 + speed * t;
        return n;
    };
    const size_t behind0 = behind(0);
    size_t inside = 0, maxBehind = behind0;
    int substeps = 0;
    double maxDisplacementVoxels = 0;
    test::runUntil(sim, end, [&](const SubstepStats& s) {
        ++substeps;
        maxDisplacementVoxels = std::max(maxDisplacementVoxels, speed * s.dt / dx);
        for (const auto& x : P.position) inside += sim.solids().phi(openvdb::Vec3d(x)) < 0;
        maxBehind = std::max(maxBehind, behind(sim.time()));
    });
    std::printf(
        "plate 2 voxels thick at %.1f m/s, %d substeps (the plate moves <= %.2f voxels in one): "
        "%zu particles behind it at the start, at most %zu later (%zu leaked), %zu "
        "particle-substeps "
        "inside it\n",
        speed, substeps, maxDisplacementVoxels, behind0, maxBehind, maxBehind - behind0, inside);
    EXPECT_LE(maxDisplacementVoxels, sim.scene().solver.cfl + 1e-9);
    EXPECT_EQ(maxBehind, behind0);
    EXPECT_EQ(inside, 0u);
}
