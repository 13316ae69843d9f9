// Results do not depend on the number of threads beyond round-off.
//
// Reference: the same scene run on 1 and 2 TBB threads. Every gather visits particles
// in sorted order and every leaf loop writes only its own voxels, so the two runs may
// differ only by round-off in OpenVDB's own parallel reductions: after 20 substeps of a
// splash, particle positions agree to 1e-6 of the domain size and the counts exactly.
#include "physics_util.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

using namespace capillary;

namespace {
Particles runWithThreads(int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    Simulation sim(test::sceneFrom(R"(
domain: {min: [0, 0, 0], max: [0.03, 0.03, 0.03], dx: 0.001}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.03, 0.008, 0.03]}
    - sphere: {center: [0.015, 0.018, 0.015], radius: 0.005, velocity: [0.2, -0.5, 0]}
colliders:
  - sphere: {center: [0.022, 0.006, 0.015], radius: 0.004}
)"));
    for (int i = 0; i < 20; ++i) sim.substep(sim.nextTimeStep(1.0));
    return sim.particles();
}
}  // namespace

TEST(ThreadCount, OneAndTwoThreadsAgree) {
    const Particles a = runWithThreads(1), b = runWithThreads(2);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, double((a.position[i] - b.position[i]).length()));
    std::printf("largest position difference 1 vs 2 threads: %.3e m\n", worst);
    EXPECT_LT(worst, 1e-6 * 0.03);
}
