// The viscosity stage at its extremes and in the talk's roughness band.
//
// A stiff column on a plate: a column of very viscous liquid (μ = 1000 Pa·s, a hundred
// times honey's 10 Pa·s) 6 mm across and 40 mm tall falls 10 mm onto a plate and piles
// up, for 2 s at the CFL limit (the viscous time ρdx²/μ is 1e-6 s, a thousandth of the
// substep: only an implicit step survives). Asserted: no blow-up — the kinetic energy never exceeds the potential
// energy the column had above the plate, the speed never exceeds free fall from the
// top (√(2gh)), and the liquid's level-set volume stays within 10% of its first value
// (the column is 6 voxels across, so that volume itself is only good to several %).
//
// Roughness band (the talk §2, Fig. 2c): a water drop (R = 2 mm, σ = 0.072 N/m,
// μ = 1e-3 Pa·s) sits on a plate tilted 30° (gravity tilted) and slides. With the
// collider's roughness multiplier 10 within one voxel of the plate it must slide
// measurably slower than with 1: asserted, its centroid travels at least 3% less in
// 25 ms (measured 1.491 against 1.413 mm, 5.2% less; free sliding would be 1.53 mm: a
// drop with no contact angle touches the plate over a small patch, so the band acts on
// little of it — with adhesion (the contact-angle issue) it will act on more).
#include "physics_util.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace capillary;

TEST(ViscousExtremes, StiffColumnOnAPlateStaysBounded) {
    const char* kColumn = R"(
domain: {min: [0, 0, 0], max: [0.03, 0.055, 0.03], dx: 0.001}
time: {end: 2.0, fps: 24}
fluid:
  viscosity: 1000
  bodies:
    - box: {min: [0.012, 0.012, 0.012], max: [0.018, 0.052, 0.018]}
colliders:
  - half_space: {point: [0, 0.002, 0], normal: [0, 1, 0]}
)";
    Simulation sim(test::sceneFrom(kColumn));
    const double g = 9.81, rho = 1000, volume0 = 0.006 * 0.006 * 0.040;
    // Potential energy above the plate (centre of mass 0.032 − 0.002 m up).
    const double potential = rho * volume0 * g * 0.030;
    const double freeFall = std::sqrt(2 * g * 0.050);
    double maxKE = 0, maxSpeed = 0, worstVolume = 0, firstVolume = 0;
    int maxIterations = 0;
    test::runUntil(sim, 2.0, [&](const SubstepStats& s) {
        if (firstVolume == 0) firstVolume = s.volume;
        maxKE = std::max(maxKE, s.kineticEnergy);
        maxSpeed = std::max(maxSpeed, s.maxSpeed);
        worstVolume = std::max(worstVolume, std::abs(s.volume / firstVolume - 1));
        maxIterations = std::max(maxIterations, s.viscosityIterations);
    });
    std::printf(
        "mu = 1000 Pa s column, 2 s, %lld substeps: max KE %.3g J (potential %.3g J), "
        "max speed %.3f m/s (free fall %.3f), level-set volume %.3g m^3 at the first "
        "substep (body %.3g), within %.1f%% of it after, at most %d viscosity "
        "iterations\n",
        static_cast<long long>(sim.step()), maxKE, potential, maxSpeed, freeFall, firstVolume,
        volume0, 100 * worstVolume, maxIterations);
    EXPECT_LT(maxKE, potential);
    EXPECT_LT(maxSpeed, freeFall);
    EXPECT_LT(worstVolume, 0.10);
}

namespace {
// Distance (m) the drop's particle centroid travels down the slope in `duration`.
double slideDistance(double multiplier, double duration) {
    const double angle = 30 * M_PI / 180, g = 9.81;
    const std::string yaml =
        fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.016, 0.006, 0.006], dx: 0.00025}}
time: {{fps: 1000}}
gravity: [{gx}, {gy}, 0]
fluid:
  surface_tension: 0.072
  viscosity: 0.001
  bodies:
    - sphere: {{center: [0.004, 0.0025, 0.003], radius: 0.002}}
colliders:
  - half_space: {{point: [0, 0.0005, 0], normal: [0, 1, 0],
                  roughness: {{viscosity_multiplier: {m}, band_voxels: 1}}}}
)",
                    fmt::arg("gx", g * std::sin(angle)), fmt::arg("gy", -g * std::cos(angle)),
                    fmt::arg("m", multiplier));
    Simulation sim(test::sceneFrom(yaml));
    const double x0 = test::particleCentroid(sim.particles())[0];
    test::runUntil(sim, duration);
    const double d = test::particleCentroid(sim.particles())[0] - x0;
    std::printf(
        "drop on a 30 deg plate, roughness multiplier %g: slid %.3f mm in %.0f ms "
        "(%lld substeps)\n",
        multiplier, 1e3 * d, 1e3 * duration, static_cast<long long>(sim.step()));
    return d;
}
}  // namespace

TEST(ViscousExtremes, RoughnessBandSlowsASlidingDrop) {
    const double smooth = slideDistance(1, 0.025), rough = slideDistance(10, 0.025);
    EXPECT_GT(smooth, 0);
    EXPECT_LT(rough, 0.97 * smooth);  // measured 0.948
}
