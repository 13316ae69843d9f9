// Seeding and the time-step limits, checked against what they must give exactly.
//
// Seeding: overlapping bodies seed their union once (two copies of one sphere give the
// particles of one); a body's particles fill it inset by (r − s/2)·dx (seedingInset), so
// the rebuilt surface of a seeded ball lies on the ball: its level-set volume within 3%
// of 4/3 πR³ at R = 8 voxels (measured −2.6%: on a convex surface the kernel average
// pulls the surface a further ~0.07 voxel in; seeding the full ball put it 0.7 voxel
// outside, +27%).
// Time step: with surface tension the capillary limit c √(ρ dx³/(2πσ)) applies exactly
// when it is the smallest, and the stats name it.
#include "physics_util.h"

#include "capillary/sim/time_step.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

using namespace capillary;

namespace {
std::string ballScene(int copies) {
    std::string bodies;
    for (int i = 0; i < copies; ++i)
        bodies += "    - sphere: {center: [0.004, 0.004, 0.004], radius: 0.002}\n";
    return fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.008, 0.008, 0.008], dx: 0.00025}}
gravity: [0, 0, 0]
fluid:
  bodies:
{})",
                       bodies);
}
}  // namespace

TEST(Seeding, OverlappingBodiesSeedTheirUnionOnce) {
    const Simulation one(test::sceneFrom(ballScene(1)));
    const Simulation two(test::sceneFrom(ballScene(2)));
    EXPECT_EQ(one.particles().size(), two.particles().size());
}

TEST(Seeding, RebuiltSurfaceLiesOnTheSeededBall) {
    const Simulation sim(test::sceneFrom(ballScene(1)));
    const double R = 0.002, exact = 4.0 / 3.0 * M_PI * R * R * R;
    std::printf("ball R = 8 voxels: level-set volume %+.2f%% of 4/3 pi R^3\n",
                100 * (sim.fluidVolume() / exact - 1));
    EXPECT_NEAR(sim.fluidVolume() / exact, 1.0, 0.03);
}

TEST(TimeStep, CapillaryLimitWhenSmallest) {
    StepLimits l;
    l.dx = 1e-4;
    l.cfl = 1;
    l.maxSpeed = 0.01;  // CFL alone: 1e-2 s
    l.density = 1000;
    l.surfaceTension = 0.072;
    l.capillaryCfl = 0.5;
    l.frameLength = 1.0;
    l.maxSubsteps = 1000000;
    const double expected = 0.5 * std::sqrt(1000 * 1e-12 / (2 * M_PI * 0.072));
    const TimeStep ts = chooseTimeStep(l, /*timeToFrame=*/1.0);
    EXPECT_EQ(ts.limit, StepLimit::Capillary);
    EXPECT_DOUBLE_EQ(ts.dt, expected);
    EXPECT_STREQ(stepLimitName(ts.limit), "capillary");
    l.surfaceTension = 0;  // off: the CFL limit is back
    const TimeStep noTension = chooseTimeStep(l, 1.0);
    EXPECT_EQ(noTension.limit, StepLimit::Cfl);
    EXPECT_DOUBLE_EQ(noTension.dt, 1e-2);
}
