// A pool at rest in a closed box stays at rest (hydrostatic balance).
//
// Reference: u = 0, p = ρ g (H − y). After 1 s the largest particle speed must stay
// below 1% of the gravity-wave speed √(gH), and the free surface (the φf = 0 crossing
// on the centre column) within half a voxel of its initial height.
#include "physics_util.h"

#include <gtest/gtest.h>

using namespace capillary;

namespace {
const char* kPool = R"(
domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.02], dx: 0.002}
time: {end: 1.0, fps: 24}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.04, 0.02, 0.02]}
)";

// Height of the φf = 0 crossing above y = 0 on the column through (x, z).
double surfaceHeight(const Simulation& sim, double x, double z) {
    const GridGeometry& g = sim.geometry();
    auto acc = sim.fluidSdf().getConstAccessor();
    const openvdb::Coord c0 = g.cellOf({x, 0.001, z});
    for (int j = 0; j + 1 < g.cells()[1]; ++j) {
        const openvdb::Coord a(c0[0], j, c0[2]), b(c0[0], j + 1, c0[2]);
        const double pa = acc.getValue(a), pb = acc.getValue(b);
        if (pa < 0 && pb >= 0) return g.cellCenter(a)[1] + g.dx() * pa / (pa - pb);
    }
    return -1;
}
}  // namespace

TEST(PoolAtRest, StaysAtRestForOneSecond) {
    Simulation sim(test::sceneFrom(kPool));
    const double H = 0.02, g = 9.81, dx = 0.002;
    const double h0 = surfaceHeight(sim, 0.021, 0.011);
    ASSERT_GT(h0, 0);
    double maxSpeed = 0;
    test::runUntil(sim, 1.0,
                   [&](const SubstepStats& s) { maxSpeed = std::max(maxSpeed, s.maxSpeed); });
    const double h1 = surfaceHeight(sim, 0.021, 0.011);
    EXPECT_LT(sim.maxParticleSpeed(), 0.01 * std::sqrt(g * H));
    EXPECT_NEAR(h1, h0, 0.5 * dx);
    // The averaged-sphere surface (r = 1 voxel) sits ~0.7 voxel above the outermost
    // particles: recorded, not asserted (README, limitations).
    std::printf("surface %.3f voxels above the seeded height, moved %.3f voxels in 1 s\n",
                (h0 - H) / dx, (h1 - h0) / dx);
}
