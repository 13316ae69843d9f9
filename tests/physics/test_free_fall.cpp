// A ball of fluid in free fall, touching nothing, accelerates with g.
//
// Reference: centroid displacement ½ g t² (the pressure of a free ball is zero and the
// projection must not change a uniform field). Tolerance 1% of ½ g t² after 0.1 s.
// The substep advects with the previous substep's velocity (DESIGN's stage order), a
// first-order lag of ½ g t²/N after N substeps; cfl 0.2 gives N ≈ 150, a 0.7% lag.
#include "physics_util.h"

#include <gtest/gtest.h>

using namespace capillary;

TEST(FreeFall, CentroidFollowsHalfGTSquared) {
    const char* scene = R"(
domain: {min: [0, -0.06, 0], max: [0.02, 0.02, 0.02], dx: 0.001}
time: {fps: 100}
solver: {cfl: 0.2}
fluid:
  bodies:
    - sphere: {center: [0.01, 0.01, 0.01], radius: 0.004}
)";
    Simulation sim(test::sceneFrom(scene));
    const openvdb::Vec3d c0 = test::particleCentroid(sim.particles());
    const double t = 0.1, g = 9.81;
    test::runUntil(sim, t);
    const openvdb::Vec3d c1 = test::particleCentroid(sim.particles());
    const double expected = 0.5 * g * t * t;  // 4.905 cm
    EXPECT_NEAR(c0[1] - c1[1], expected, 0.01 * expected);
    EXPECT_NEAR(c1[0], c0[0], 1e-3 * expected) << "no sideways drift";
    EXPECT_NEAR(c1[2], c0[2], 1e-3 * expected) << "no sideways drift";
}
