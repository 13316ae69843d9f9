// Galilean invariance of the contact angle (issue 6): "the same sessile drop on a plate
// translating at 0.2 m/s keeps its angle within 2° of the static case".
//
// The sessile drop of test_sessile_drop.cpp (a hemisphere R0 = 1 mm of water, σ = 0.072,
// no gravity, inviscid, θ = 60°) on a plate y ≤ 0 that is a box *mesh* collider (analytic
// boxes are static) with contact_angle 60, translating along x at U = 0.2 m/s by rigid
// keyframes; the drop starts with the plate's velocity, so in the plate's frame it is
// the static sessile drop. The reference is the same scene with the same mesh plate at
// rest (U = 0), so the difference isolates the motion. The drop starts at x0 = −U·end/2
// and the domain leaves 2.6 mm (the quarter test's extent) between its axis and the
// walls at either end of its travel.
//
// The whole drop, not a half with a symmetry plane at z = 0, so that the check does not
// rest on the domain walls' mirror (test_symmetry_planes.cpp checks that on its own).
//
// The apparent angle is the spherical cap fitted (tests/physics/spherical_cap.h) with its
// axis on the plate's frame, x = x0 + U t, z = 0, averaged over the window; the drop
// rocks about its equilibrium (period ≈ 10 ms), identically in both runs when the solver
// is Galilean, so the two means can be compared over the same window.
#include "box_mesh.h"
#include "drop_util.h"
#include "spherical_cap.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace capillary {
namespace {

constexpr double kR0 = 1e-3;  // m, the hemisphere's radius
constexpr double kDeg = M_PI / 180;
constexpr double kMargin = 0.0026;  // m, axis to the domain wall (the quarter test's extent)

struct GalileanRun {
    double meanAngle = 0, meanBase = 0;  // radians, m: time means over the window
    double maxCentroidLag = 0;           // m, largest |x_c − (x0 + U t)| over the window
    double meanCentroidLag = 0;          // m, its time mean (signed)
    double particleLoss = 0;             // largest 1 − N/N0
    int substeps = 0, samples = 0;
    double wallSeconds = 0;
};

// The drop at x0 = −U·end/2 with velocity U on a mesh plate translating at U. Runs to
// `end`, averages over the last `window` seconds.
GalileanRun runDrop(double U, double theta, double cellsPerRadius, double end, double window) {
    const auto t0 = std::chrono::steady_clock::now();
    const double dx = kR0 / cellsPerRadius;
    const double x0 = -0.5 * U * end;
    // The domain: x0 − margin to x0 + U·end + margin, rounded out to whole cells about 0.
    const double xHalf = std::ceil((std::abs(x0) + kMargin) / dx) * dx;
    const double zMin = -kMargin;
    // The plate spans the domain for the whole run; its top face y = 0 lies on a cell
    // face (the domain starts at y = −3dx).
    const openvdb::Vec3d lo(-xHalf - 0.001 - std::abs(U) * end, -0.001, -kMargin - 0.001);
    const openvdb::Vec3d hi(xHalf + 0.001, 0.0, kMargin + 0.001);
    const std::string plate = fmt::format(
        "  - mesh:\n      file: {}\n      contact_angle: {}\n      keyframes:\n"
        "        - {{time: 0}}\n        - {{time: {}, translation: [{}, 0, 0]}}\n",
        test::writeBoxMeshFile(fmt::format("galilean-plate-{:.0f}.off", U * 1000), lo, hi), theta,
        end, U * end);
    const std::string yaml = fmt::format(R"(
domain: {{min: [{0}, {1}, {2}], max: [{3}, 0.0019, {4}], dx: {5}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  surface_tension: 0.072
  bodies:
    - sphere: {{center: [{6}, 0, 0], radius: {7}, velocity: [{8}, 0, 0]}}
colliders:
)",
                                         -xHalf, -3 * dx, zMin, xHalf, kMargin, dx, x0, kR0, U) +
                             plate;
    Simulation sim(test::sceneFrom(yaml));
    const double n0 = double(sim.particles().size());
    GalileanRun r;
    test::runUntil(sim, end, [&](const SubstepStats& s) {
        ++r.substeps;
        r.particleLoss = std::max(r.particleLoss, 1 - double(s.particles) / n0);
        EXPECT_TRUE(std::isfinite(s.kineticEnergy));
        const double axis = x0 + U * s.time;  // the drop's axis in the plate's frame
        const double lag = test::particleCentroid(sim.particles())[0] - axis;
        if (std::fmod(s.time + 1e-9, 0.002) < 1e-8) {
            std::printf("  U %.2f m/s, t %4.1f ms: centroid - plate frame %+.4f mm\n", U,
                        s.time * 1e3, lag * 1e3);
            std::fflush(stdout);
        }
        if (s.time < end - window) return;
        const test::SphericalCap cap =
            test::fitSphericalCap(sim.fluidSdf(), sim.geometry(), /*wall=*/0.0, /*skip=*/2 * dx,
                                  /*axisX=*/axis, /*axisZ=*/0);
        r.meanAngle += cap.angle();
        r.meanBase += cap.baseRadius();
        r.meanCentroidLag += lag;
        r.maxCentroidLag = std::max(r.maxCentroidLag, std::abs(lag));
        ++r.samples;
    });
    r.meanAngle /= r.samples;
    r.meanBase /= r.samples;
    r.meanCentroidLag /= r.samples;
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "sessile drop theta %.0f deg, R0/dx %.0f, mesh plate moving with the drop, U = %.2f m/s, "
        "%.0f ms (%d substeps), "
        "window %.0f-%.0f ms: mean apparent angle %.2f deg, base %.3f mm; centroid - plate "
        "frame: mean %+.4f mm, max %.4f mm (%.2f voxel); particles lost %.2f%%; %.0f s wall\n",
        theta, cellsPerRadius, U, end * 1e3, r.substeps, (end - window) * 1e3, end * 1e3,
        r.meanAngle / kDeg, r.meanBase * 1e3, r.meanCentroidLag * 1e3, r.maxCentroidLag * 1e3,
        r.maxCentroidLag / dx, 100 * r.particleLoss, r.wallSeconds);
    return r;
}

TEST(SessileGalilean, TranslatingPlateKeepsTheAngle) {
    // R0/dx = 6 (the static tests use 8) keeps the two whole drops to minutes; the same
    // comparison at 6 and 8 from capillary-run's frames is `scripts/verify.py --full
    // sessile-galilean`.
    const double U = 0.2, theta = 60, cells = 6, end = 0.02, window = 0.01;
    const GalileanRun rest = runDrop(0, theta, cells, end, window);
    const GalileanRun moving = runDrop(U, theta, cells, end, window);
    std::printf("moving - static: %+.2f deg\n", (moving.meanAngle - rest.meanAngle) / kDeg);
    // The issue's bound.
    EXPECT_NEAR(moving.meanAngle / kDeg, rest.meanAngle / kDeg, 2.0);
    // The drop moves with the plate: its particle centroid stays within 0.4 mm (2.4
    // voxels; the plate travels 4 mm) of the plate's frame over the window. Not a
    // physical bound, the measured lag with a margin: it grows with time, like a steady
    // deceleration (−0.05 mm at 10 ms, −0.30 mm at 20 ms, 1.8 voxels; at R0/dx = 8
    // −0.32 mm), so the drop does not quite move with the plate — and the drop at rest
    // drifts too (−0.09 mm at 20 ms; +0.04 mm at 8): the bounds hold both so that a
    // regression fails. Not the moving collider: sliding at ±U over a static analytic
    // box plate the drop lags as much.
    EXPECT_LT(moving.maxCentroidLag, 0.4e-3);
    EXPECT_LT(rest.maxCentroidLag, 0.15e-3);
    EXPECT_LT(moving.particleLoss, 0.01);
    EXPECT_LT(rest.particleLoss, 0.01);
}

}  // namespace
}  // namespace capillary
