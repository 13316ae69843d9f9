// The l = 2 oscillation of a free drop: Rayleigh's period.
//
// Reference (Rayleigh 1879, inviscid, air density neglected): a drop of radius R deformed
// in its l = 2 mode oscillates with period T = 2π √(ρR³/(8σ)); R = 2 mm water: 23.4 ms.
// The drop starts at rest as the union of two spheres of radius 0.9526 R whose centres
// are ±0.1 R apart along y (volume 4/3 πR³; polar radius 1.053 R, equatorial 0.947 R:
// a 5% deformation, mostly l = 2). The deformation polar − equatorial radius (φf = 0
// crossings along y and x) crosses its mean every half period; T is twice the mean
// spacing of its crossings over ~1.4 periods. Tolerance (issue 7): 5% at R/dx = 16.
// Measured 2026-12-17 (fitted curvature): +4.45% at capillary_cfl 1 (499 substeps), +3.45%
// at 0.5. The viscous-drop experiment's inviscid runs, timed by the quadrupole's zero
// crossings over 2 periods, read +3.2% at R/dx 12 and +3.0% at 16 at c = 1.
#include "drop_util.h"

#include <gtest/gtest.h>

#include <vector>

using namespace capillary;

TEST(OscillatingDrop, RayleighPeriodWithinFivePercentAtSixteenCellsPerRadius) {
    const double R = 0.002, dx = R / 16;
    const double rayleigh = 2 * M_PI * std::sqrt(test::kWaterRho * R * R * R / (8 * test::kWaterSigma));
    // In the octant the sphere at +0.1 R and its mirror image across y = 0 form the union.
    Simulation sim(test::sceneFrom(test::octantScene(
        1.6 * R, dx,
        fmt::format("    - sphere: {{center: [0, {}, 0], radius: {}}}", 0.1 * R, 0.95258 * R))));
    std::vector<double> t, d;
    const double runFor = 1.4 * rayleigh;
    while (sim.time() < runFor) {
        test::runSubsteps(sim, 1);
        t.push_back(sim.time());
        d.push_back(test::surfaceExtent(sim, 1) - test::surfaceExtent(sim, 0));
    }
    // Mean deformation over the run's whole oscillations, then its crossings.
    double mean = 0;
    for (double v : d) mean += v;
    mean /= double(d.size());
    std::vector<double> crossings;
    for (size_t i = 1; i < d.size(); ++i) {
        const double a = d[i - 1] - mean, b = d[i] - mean;
        if (a * b < 0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
    }
    // Particle noise can make the deformation graze its mean: keep crossings at least a
    // tenth of a period apart.
    std::vector<double> kept;
    for (double c : crossings)
        if (kept.empty() || c - kept.back() > 0.1 * rayleigh) kept.push_back(c);
    ASSERT_GE(kept.size(), 3u) << "the deformation did not oscillate";
    const double period = 2 * (kept.back() - kept.front()) / double(kept.size() - 1);
    std::printf("R/dx = 16: initial deformation %.3f R; period %.2f ms vs Rayleigh %.2f ms "
                "(%+.2f%%) from %zu crossings, %lld substeps\n",
                d.front() / R, 1e3 * period, 1e3 * rayleigh, 100 * (period / rayleigh - 1),
                kept.size(), static_cast<long long>(sim.step()));
    EXPECT_NEAR(period / rayleigh, 1.0, 0.05);
}
