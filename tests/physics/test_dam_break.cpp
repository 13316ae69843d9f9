// Dam break: the liquid's volume after 2 s against the start.
//
// Reference: incompressible flow conserves volume exactly. The liquid is the region the
// particles fill (Simulation::liquidVolume: φf < −inset, the seeding inset (r − s/2)·dx);
// what the FLIP loop gains or loses there comes from particle-spacing drift (the density
// correction holds it). Asserted: within 3% of the start after 2 s (issue 2); measured
// −0.23% (2026-12-24; the splash's thin sheets read up to +22% on the way, where sheets
// one particle thick are wider than their particles).
// The level set a renderer shows lies `inset` beyond that region, so its volume adds
// (free-surface area) × inset: +3.62% at 2 s as the column spreads over the floor. It is
// held under 7% so that a regression of the surface fails too.
// The mass itself is the particle count, and no particle may go: reseeding passes a
// crowded cell's excess to its neighbours (particles/seeding.h) instead of deleting it.
// Before (2026-12-24, the walls exact mirrors) the thinning deleted 1.45% of the
// particles in the splash and the liquid read −2.06%; before the walls were mirrors,
// 4.9% and +2.1%, the rest spread ~7% below the seeding density.
#include "physics_util.h"

#include <gtest/gtest.h>

using namespace capillary;

TEST(DamBreak, VolumeDriftUnderThreePercentOverTwoSeconds) {
    const char* scene = R"(
domain: {min: [0, 0, 0], max: [0.08, 0.04, 0.01], dx: 0.002}
time: {end: 2.0, fps: 24}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.03, 0.03, 0.01]}
)";
    Simulation sim(test::sceneFrom(scene));
    const double n0 = double(sim.particles().size());
    test::runUntil(sim, 0.01);
    const double v0 = sim.fluidVolume(), liquid0 = sim.liquidVolume();
    double worst = 0, worstLiquid = 0;
    test::runUntil(sim, 2.0, [&](const SubstepStats& s) {
        worst = std::max(worst, std::abs(s.volume / v0 - 1));
        worstLiquid = std::max(worstLiquid, std::abs(s.liquidVolume / liquid0 - 1));
    });
    const double liquidDrift = sim.liquidVolume() / liquid0 - 1;
    const double drift = sim.fluidVolume() / v0 - 1;
    std::printf(
        "dam break: liquid %.4g -> %.4g m^3 (%+.2f%%, worst during the run %.1f%%); "
        "level set %.4g -> %.4g m^3 (%+.2f%%, worst %.1f%%)\n",
        liquid0, sim.liquidVolume(), 100 * liquidDrift, 100 * worstLiquid, v0, sim.fluidVolume(),
        100 * drift, 100 * worst);
    const double particleLoss = 1 - double(sim.particles().size()) / n0;
    std::printf("dam break: particles %.0f -> %zu (%.2f%% lost)\n", n0, sim.particles().size(),
                100 * particleLoss);
    EXPECT_LT(std::abs(liquidDrift), 0.03);
    EXPECT_LT(std::abs(drift), 0.07);
    EXPECT_EQ(particleLoss, 0.0);
}
