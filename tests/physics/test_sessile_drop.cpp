// Sessile drops (issue 6): a hemisphere of water on a plate with contact angle θ, no
// gravity, relaxes to the spherical cap of its volume at θ. One quarter is simulated:
// the domain walls x = 0 and z = 0 are free-slip symmetry planes through the drop's axis.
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

// The quarter drop at R0/dx = cellsPerRadius, the plate y ≤ 0 a box collider; viscosity
// μ (Pa·s, 0 = inviscid).
std::string sessileScene(double theta, double cellsPerRadius, double viscosity = 0) {
    const double dx = kR0 / cellsPerRadius;
    return fmt::format(R"(
domain: {{min: [0, {0}, 0], max: [0.0026, 0.0019, 0.0026], dx: {1}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  surface_tension: 0.072
  viscosity: {4}
  bodies:
    - sphere: {{center: [0, 0, 0], radius: {2}}}
colliders:
  - box: {{min: [-0.003, -0.001, -0.003], max: [0.003, 0.0, 0.003], contact_angle: {3}}}
)",
                       -3 * dx, dx, kR0, theta, viscosity);
}

struct CapHistory {
    double meanAngle = 0, meanBase = 0;  // radians, m: time means over the window
    double volumeDrift = 0;              // largest |V − V(0)| / V(0) of the level set
    double particleLoss = 0;             // particles removed / initial (the mass)
    int samples = 0;
};

// Runs to `end` and averages the fitted cap (tests/physics/spherical_cap.h, the points
// more than 2 voxels above the plate) over the last `window` seconds.
//
// Inviscid, with a free contact line, the drop rocks about its equilibrium for many
// periods (≈ 10 ms), and for a drop released far from it the rocking is large: a
// hemisphere on a 45° wall at R0/dx = 8 swings between 15° and 90° (apex 0.30–1.04 mm)
// through the whole run. The time mean of the fitted angle is then near θ, but the mean
// fitted base is not the equilibrium's (base is convex in the shape: +16% at 45°, where
// the mean wall contact radius was the cap's 1.449 mm to 0.1%). A viscosity damps the
// rocking and leaves the equilibrium alone (a static shape does not depend on μ; the
// contact line still moves, by the slip of the face half a voxel above the no-slip
// wall): μ = 0.02 Pa·s (Oh = 0.075) settles that drop within 10 ms.
CapHistory relax(double theta, double cellsPerRadius, double end, double window,
                 double viscosity = 0) {
    Simulation sim(test::sceneFrom(sessileScene(theta, cellsPerRadius, viscosity)));
    const double dx = sim.geometry().dx();
    const double v0 = sim.fluidVolume();
    const double n0 = double(sim.particles().size());
    CapHistory h;
    test::runUntil(sim, end, [&](const SubstepStats& s) {
        h.particleLoss = std::max(h.particleLoss, 1 - double(s.particles) / n0);
        h.volumeDrift = std::max(h.volumeDrift, std::abs(s.volume - v0) / v0);
        if (s.time < end - window) return;
        const test::SphericalCap cap =
            test::fitSphericalCap(sim.fluidSdf(), sim.geometry(), /*wall=*/0.0, /*skip=*/2 * dx);
        h.meanAngle += cap.angle();
        h.meanBase += cap.baseRadius();
        ++h.samples;
    });
    h.meanAngle /= h.samples;
    h.meanBase /= h.samples;
    std::printf(
        "sessile drop theta %.0f deg, R0/dx %.0f, mu %g Pa s: time-mean apparent angle %.2f deg, "
        "base radius %.3f mm (cap of the same volume %.3f mm), level-set volume drift %.2f%%, "
        "particles lost %.2f%%\n",
        theta, cellsPerRadius, viscosity, h.meanAngle * 180 / M_PI, h.meanBase * 1e3,
        test::capBaseRadius(2.0 / 3 * M_PI * kR0 * kR0 * kR0, theta * M_PI / 180) * 1e3,
        100 * h.volumeDrift, 100 * h.particleLoss);
    return h;
}

constexpr double kDeg = M_PI / 180;
const double kHemisphereVolume = 2.0 / 3 * M_PI * kR0 * kR0 * kR0;

TEST(SessileDrop, NinetyDegreesKeepsTheHemisphere) {
    // The hemisphere is already the θ = 90° cap: it must stay (angle within 3°, base
    // radius within 5% of R0). The same drop at 8 and 16 voxels per radius, from
    // capillary-run's frames: `scripts/verify.py --full sessile-drop`.
    const CapHistory h = relax(90, 8, 0.03, 0.02);
    EXPECT_NEAR(h.meanAngle / kDeg, 90.0, 3.0);
    EXPECT_NEAR(h.meanBase, kR0, 0.05 * kR0);
    EXPECT_LT(h.volumeDrift, 0.03);
    EXPECT_LT(h.particleLoss, 0.01);
}

TEST(SessileDrop, SixtyDegreesSpreadsToItsCap) {
    // θ = 60°: the cap of the hemisphere's volume has base radius 1.276 mm. The bounds
    // (±3°, 5%) are the ones claimed at 16 voxels per radius, held here at 8, inviscid.
    const CapHistory h = relax(60, 8, 0.03, 0.02);
    const double cap = test::capBaseRadius(kHemisphereVolume, 60 * kDeg);
    EXPECT_NEAR(h.meanAngle / kDeg, 60.0, 3.0);
    EXPECT_NEAR(h.meanBase, cap, 0.05 * cap);
    // The mass (particles) is kept; the level set's volume reading grows as the drop
    // flattens onto the wall (+10.7% measured: the ghost surface meets the wall with no
    // inset, and the base grows) — a reading, bounded here so that it cannot grow.
    EXPECT_LT(h.particleLoss, 0.01);
    EXPECT_LT(h.volumeDrift, 0.15);
}

TEST(SessileDrop, HundredTwentyDegreesContractsToItsCap) {
    // Past 90° (the plane continued beneath the liquid, levelset/contact_angle.h): the
    // cap of the hemisphere's volume at 120° has base radius 0.727 mm; past 90° the bounds
    // are looser (5°, 6%): the continuation under the liquid is not Algorithm 1's.
    const CapHistory h = relax(120, 8, 0.03, 0.02);
    const double cap = test::capBaseRadius(kHemisphereVolume, 120 * kDeg);
    EXPECT_NEAR(h.meanAngle / kDeg, 120.0, 5.0);
    EXPECT_NEAR(h.meanBase, cap, 0.06 * cap);
    EXPECT_LT(h.particleLoss, 0.01);
    EXPECT_LT(h.volumeDrift, 0.06);
}

// Stability at the extremes: a full-wetting wall (θ = 0°, the drop becomes a film) and a
// neutral one, 2000 substeps at the default time step. Energy bound: the kinetic energy
// can never exceed the surface energy the drop can release, σ times its free surface
// (the quarter hemisphere, πR0²/2) plus the plate it can wet (for θ = 0 each wetted
// square metre releases σ): KE ≤ σ (πR0²/2 + plate area). The mass is the particles
// (asserted lost < 3%, the issue's volume bound). The level set's volume reading is
// reported too, and for the film it is far off (+190–260% measured: a film under two
// voxels thick reads as one voxel-radius sphere per particle, as spray does — README
// limitations); on the neutral wall it wanders by a few per cent at this coarse
// R0/dx = 6, as the free static drop's does — bounded so that it cannot grow.
// At the scene defaults (max_particles_per_cell 16).
void runStable(double theta, double volumeReadingBound) {
    constexpr double kLossBound = 0.03;  // the issue's "volume within 3%"
    Simulation sim(test::sceneFrom(sessileScene(theta, 6)));
    const double v0 = sim.fluidVolume();
    const double n0 = double(sim.particles().size());
    const double plate = 0.0026 * 0.0026;
    const double bound = 0.072 * (M_PI * kR0 * kR0 / 2 + plate);
    double keMax = 0, drift = 0, loss = 0;
    test::runSubsteps(sim, 2000, [&](const SubstepStats& s) {
        keMax = std::max(keMax, s.kineticEnergy);
        drift = std::max(drift, std::abs(s.volume - v0) / v0);
        loss = std::max(loss, std::abs(1 - double(s.particles) / n0));
        ASSERT_TRUE(std::isfinite(s.kineticEnergy));
    });
    std::printf(
        "theta %.0f deg, max %d particles per cell, 2000 substeps (%.1f ms): max KE %.3g J "
        "(bound %.3g J), particles lost %.2f%%, largest level-set volume drift %.2f%%\n",
        theta, sim.scene().solver.maxParticlesPerCell, sim.time() * 1e3, keMax, bound, 100 * loss,
        100 * drift);
    EXPECT_LT(keMax, bound);
    EXPECT_LT(loss, kLossBound);
    EXPECT_LT(drift, volumeReadingBound);
}

// The film: the inviscid sub-voxel film (611 particles, 0.46 voxel thick once spread)
// reaches the far walls by 10 ms and sloshes at up to ~1 m/s, heaping; the heap crowds
// cells past max_particles_per_cell (16, the default), whose excess reseeding moves to
// their neighbours (particles/seeding.h). The issue's "volume within 3%" bounds the
// particles here (they are the mass): none may be lost, since reseeding moves a crowded
// cell's excess instead of deleting it (a deleting rule loses about 1% on this film).
TEST(SessileDrop, FullWettingFilmStaysBoundedForTwoThousandSubsteps) { runStable(0, 3.0); }
TEST(SessileDrop, NeutralWallStaysBoundedForTwoThousandSubsteps) { runStable(90, 0.12); }

// Low angles, where the inviscid drop rocks hardest, with the rocking damped (relax()
// above): θ = 45° at R0/dx = 8, μ = 0.02 Pa·s, 30 ms, the mean over the last 10 ms.
// Reference: the cap of the hemisphere's volume, 45°, base 1.449 mm. The ±3° and 5%
// claimed at 16 voxels per radius are asserted at 8.
TEST(SessileDrop, FortyFiveDegreesSettlesToItsCapWhenItsRockingIsDamped) {
    const CapHistory h = relax(45, 8, 0.03, 0.01, 0.02);
    const double cap = test::capBaseRadius(kHemisphereVolume, 45 * kDeg);
    EXPECT_NEAR(h.meanAngle / kDeg, 45.0, 3.0);
    EXPECT_NEAR(h.meanBase, cap, 0.05 * cap);
    EXPECT_LT(h.particleLoss, 0.01);
    EXPECT_LT(h.volumeDrift, 0.15);
}

}  // namespace
}  // namespace capillary
