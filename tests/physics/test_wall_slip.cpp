// The domain walls' ghost for sampling the velocity (grid/mac_velocity.h).
//
// - Sampler: a uniform u_x = 1 beside the floor y = 0 reads 1 everywhere with the
//   free-slip (even) ghost, and 1 − 2r with the no-slip (odd) one, r the distance beyond
//   the last samples (half a voxel in): ½ a quarter voxel in from the wall, 0 on it, with
//   a slope of 2 per voxel; between samples both read the samples.
// - A slab of inviscid water sliding at U along a free-slip floor or ceiling in zero
//   gravity is a uniform flow: no pressure, no shear, so every particle keeps U exactly.
//   Before the ghost (the missing samples outside read as 0) the particles within half a
//   voxel of the wall moved at 0.076 m/s for U = 0.1 m/s — a drag no free-slip wall
//   exerts.
#include "drop_util.h"

#include "capillary/grid/mac_velocity.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace capillary {
namespace {

TEST(WallGhost, UniformStreamBesideTheFloorSlipsOrVanishesOnTheWall) {
    const GridGeometry g(Vec3d{0, 0, 0}, Vec3d{0.004, 0.004, 0.004}, 0.001);
    auto band = openvdb::MaskGrid::create(false);
    band->setTransform(g.transform());
    band->tree().fill(openvdb::CoordBBox(openvdb::Coord(0), g.cells()), true);
    band->tree().voxelizeActiveTiles();
    MacVelocity u = MacVelocity::create(g, *band);
    for (auto it = u.comp[0]->beginValueOn(); it; ++it) it.setValue(1.f);
    const MacSampler slip(u, g, WallGhost::FreeSlip), stick(u, g, WallGhost::NoSlip);
    // Index space: cell centres at integers, the floor at y = −½, the ceiling at 3.5.
    for (double y : {-0.5, -0.25, 0.0, 1.7, 3.0, 3.25, 3.5}) {
        const openvdb::Vec3d s(1.3, y, 1.6);
        openvdb::Vec3d gradSlip, gradStick;
        const double us = slip.component(0, s, &gradSlip), un = stick.component(0, s, &gradStick);
        const double r = y < 0 ? -y : std::max(0.0, y - 3.0);  // beyond the last samples
        EXPECT_NEAR(us, 1.0, 1e-12) << "free slip at y = " << y;
        EXPECT_NEAR(gradSlip.length(), 0.0, 1e-12) << "free slip at y = " << y;
        EXPECT_NEAR(un, 1 - 2 * r, 1e-12) << "no slip at y = " << y;
        // The slope across the floor (+2 per voxel) and the ceiling (−2), 0 between the
        // samples; on the last samples themselves (y = 0, 3) it is one-sided.
        if (y < 0 && y > -0.5) EXPECT_NEAR(gradStick[1], 2, 1e-12) << "no slip at y = " << y;
        if (y > 3 && y < 3.5) EXPECT_NEAR(gradStick[1], -2, 1e-12) << "no slip at y = " << y;
        if (y > 0 && y < 3) EXPECT_NEAR(gradStick.length(), 0, 1e-12) << "no slip at y = " << y;
    }
}

// Mean and near-wall particle velocity (m/s) of a slab [ylo, yhi] sliding at 0.1 m/s in
// x, after 20 substeps.
struct Slide {
    double mean = 0, nearWall = 0;
    size_t near = 0;
};

Slide slide(double ylo, double yhi) {
    const double dx = 0.00025, height = 0.004;
    Simulation sim(test::sceneFrom(fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.02, {3}, 0.003], dx: {0}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  bodies:
    - box: {{min: [0.002, {1}, 0.001], max: [0.008, {2}, 0.002], velocity: [0.1, 0, 0]}}
)",
                                               dx, ylo, yhi, height)));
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
    std::printf(
        "slab y %.1f..%.1f mm after %.1f ms: mean u %.6f m/s, the %zu particles within "
        "half a voxel of a wall %.6f m/s (U = 0.1)\n",
        1e3 * ylo, 1e3 * yhi, 1e3 * sim.time(), r.mean, r.near, r.nearWall);
    return r;
}

TEST(WallGhost, SlabSlidingAlongFreeSlipFloorAndCeilingKeepsItsVelocity) {
    for (const auto& [lo, hi] : {std::pair{0.0, 0.002}, std::pair{0.002, 0.004}}) {
        const Slide r = slide(lo, hi);
        ASSERT_GT(r.near, 100u);
        EXPECT_NEAR(r.mean, 0.1, 1e-5);
        EXPECT_NEAR(r.nearWall, 0.1, 1e-5);
    }
}

}  // namespace
}  // namespace capillary
