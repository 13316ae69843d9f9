// Dam break: the liquid's volume after 2 s against the start.
//
// Reference: incompressible flow conserves volume exactly. The liquid is the region the
// particles fill (Simulation::liquidVolume: φf < −inset, the seeding inset (r − s/2)·dx);
// what the FLIP loop loses or gains there comes from particles deleted in crowded cells
// and from particle-spacing drift (the density correction holds it). Asserted: within 3%
// of the start after 2 s (issue 2); measured +2.1% (the splash's thin sheets read up to
// +31% on the way, where sheets one particle thick are wider than their particles).
// The level set a renderer shows lies `inset` beyond that region, so its volume adds
// (free-surface area) × inset: +5.8% at 2 s as the column spreads over the floor (the
// free surface grows from 6 to ~8 cm²; 2 cm² × 1.5 mm = 0.3 cm³ of the 0.35 cm³
// difference). It is held under 7% so that a regression of the surface fails too.
// The mass itself (the particle count) is not kept as well: reseeding's thinning of
// cells crowded past max_particles_per_cell = 16 deletes 4.9% of the particles in the
// splash (measured 2026-12-17), and the liquid reading passes because the rest spread
// ~7% below the seeding density; with a cap of 32 none is deleted and the reading grows
// 9.8% (README, limitations). The loss is held under 6% so that it cannot grow unseen.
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
    std::printf("dam break: liquid %.4g -> %.4g m^3 (%+.2f%%, worst during the run %.1f%%); "
                "level set %.4g -> %.4g m^3 (%+.2f%%, worst %.1f%%)\n",
                liquid0, sim.liquidVolume(), 100 * liquidDrift, 100 * worstLiquid, v0,
                sim.fluidVolume(), 100 * drift, 100 * worst);
    const double particleLoss = 1 - double(sim.particles().size()) / n0;
    std::printf("dam break: particles %.0f -> %zu (%.2f%% deleted by reseeding's thinning)\n", n0,
                sim.particles().size(), 100 * particleLoss);
    EXPECT_LT(std::abs(liquidDrift), 0.03);
    EXPECT_LT(std::abs(drift), 0.07);
    EXPECT_LT(particleLoss, 0.06);
}
