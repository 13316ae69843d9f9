// Dam break: the fluid volume (from φf) drifts less than 3% over 2 s.
//
// Reference: incompressible flow conserves volume exactly; what the FLIP loop loses or
// gains comes from the particle SDF and reseeding. Tolerance 3% (the issue's bound).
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
    test::runUntil(sim, 0.01);
    const double v0 = sim.fluidVolume();
    double worst = 0;
    test::runUntil(sim, 2.0, [&](const SubstepStats& s) {
        worst = std::max(worst, std::abs(s.volume / v0 - 1));
    });
    std::printf("dam break: volume %.4g -> %.4g m^3, worst drift %.2f%%\n", v0,
                sim.fluidVolume(), 100 * worst);
    EXPECT_LT(worst, 0.03);
}
