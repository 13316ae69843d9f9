// A free-slip domain wall exerts no tangential force: a slab of inviscid water sliding at
// U = 0.1 m/s along a free-slip floor or ceiling in zero gravity is a uniform flow (no
// pressure, no shear), so every particle keeps U exactly.
//
// Disabled: it fails on main (measured 2026-12-24: the particles within half a voxel of
// either wall move at 0.0760 m/s, the slab's mean 0.0983 m/s, steady from the fifth
// substep). The velocity sampler (grid/mac_velocity.h) reads a tangential component's
// lattice point outside the domain — there is none, the band ends at the walls — as 0,
// so between the last samples (half a voxel in) and the wall the velocity falls towards
// half its value: a partial no-slip on every domain wall, whatever `domain.walls` says,
// which grid→particle transfer and advection both see. The fix (branch `wall-ghost`: the
// wall's ghost, even for free slip and odd for no slip, plus the particles' images in
// the particle→grid gather) passes this test, but the octant drops then show the
// spurious currents of a whole drop, and more, which the drag had been damping
// (docs/validation.md, "Domain walls drag the half voxel beside them").
#include "drop_util.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace capillary {
namespace {

// Mean and near-wall particle velocity (m/s) of a slab [ylo, yhi] sliding at 0.1 m/s in
// x, after 20 substeps.
struct Slide { double mean = 0, nearWall = 0; size_t near = 0; };

Slide slide(double ylo, double yhi) {
    const double dx = 0.00025, height = 0.004;
    Simulation sim(test::sceneFrom(fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.02, {3}, 0.003], dx: {0}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  bodies:
    - box: {{min: [0.002, {1}, 0.001], max: [0.008, {2}, 0.002], velocity: [0.1, 0, 0]}}
)", dx, ylo, yhi, height)));
    test::runSubsteps(sim, 20);  // 50 ms: the slab's front stays 10 mm from the end wall
    Slide r;
    const Particles& p = sim.particles();
    for (size_t i = 0; i < p.size(); ++i) {
        r.mean += p.velocity[i][0];
        const double y = p.position[i][1];
        if (y < 0.5 * dx || y > height - 0.5 * dx) r.nearWall += p.velocity[i][0], ++r.near;
    }
    r.mean /= double(p.size());
    r.nearWall /= double(std::max<size_t>(r.near, 1));
    std::printf("slab y %.1f..%.1f mm after %.1f ms: mean u %.6f m/s, the %zu particles within "
                "half a voxel of a wall %.6f m/s (U = 0.1)\n",
                1e3 * ylo, 1e3 * yhi, 1e3 * sim.time(), r.mean, r.near, r.nearWall);
    return r;
}

TEST(WallSlip, DISABLED_SlabSlidingAlongFreeSlipFloorAndCeilingKeepsItsVelocity) {
    for (const auto& [lo, hi] : {std::pair{0.0, 0.002}, std::pair{0.002, 0.004}}) {
        const Slide r = slide(lo, hi);
        ASSERT_GT(r.near, 100u);
        EXPECT_NEAR(r.mean, 0.1, 1e-5);
        EXPECT_NEAR(r.nearWall, 0.1, 1e-5);
    }
}

}  // namespace
}  // namespace capillary
