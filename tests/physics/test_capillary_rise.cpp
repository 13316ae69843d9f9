// Capillary rise between two plates (issue 6): water between vertical plates w apart,
// wall contact angle θ, stands h = 2σ cos θ / (ρ g w) above the reservoir (Jurin's law,
// the mean height of the column). Half the slot is simulated: the domain wall x = 0 is
// the symmetry plane between the plates, the slot is 4 voxels deep in z between free-slip
// walls (a 2-D slot). Gravity is raised to 98.1 m/s² so that h is ~1 mm and the column
// settles within tens of milliseconds (Jurin's law holds for any g).
#include "drop_util.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace capillary {
namespace {

constexpr double kSigma = 0.072, kRho = 1000, kG = 98.1;

struct Rise { double column = 0, outside = 0; };


Rise riseBetweenPlates(double theta, double gap, double cellsAcrossGap, double viscosity, double end,
                       double window) {
    const double dx = gap / cellsAcrossGap;
    const double half = 0.5 * gap, plate = test::numberFromEnv("CAPILLARY_RISE_PLATE", 10) * dx, width = 0.006;
    const std::string yaml = fmt::format(R"(
domain: {{min: [0, 0, 0], max: [{0}, 0.0035, {1}], dx: {2}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, {3}, 0]
fluid:
  surface_tension: {4}
  viscosity: {9}
  bodies:
    - box: {{min: [0, 0, 0], max: [{0}, 0.001, {1}]}}
colliders:
  - box: {{min: [{5}, 0.0004, -0.001], max: [{6}, 0.004, {7}], contact_angle: {8}}}
)",
                                         width, 4 * dx, dx, -kG, kSigma, half, half + plate,
                                         4 * dx + 0.001, theta, viscosity);
    std::vector<std::string> overrides;  // the ghosts' offset δ, voxels (levelset/fluid_sdf.h)
    if (const char* delta = std::getenv("CAPILLARY_RISE_GHOST_OFFSET"))
        overrides.push_back(std::string("fluid.contact_extrapolation.ghost_offset=") + delta);
    Simulation sim(test::sceneFrom(yaml, overrides));
    Rise r;
    int n = 0;
    double nextPrint = 0;
    test::runUntil(sim, end, [&](const SubstepStats& s) {
        const double column = test::meanSurfaceHeight(sim, 0, half);
        const double outside = test::meanSurfaceHeight(sim, width - 0.0015, width);
        if (s.time >= nextPrint) {
            std::printf("  t %.3f  column %.3f mm  outside %.3f mm  rise %.3f mm\n", s.time,
                        column * 1e3, outside * 1e3, (column - outside) * 1e3);
            nextPrint += 0.005;
        }
        if (s.time < end - window) return;
        r.column += column;
        r.outside += outside;
        ++n;
    });
    r.column /= n;
    r.outside /= n;
    return r;
}

// A study, not part of the suite (2–30 minutes of wall time). Jurin's height does not
// depend on the viscosity, so the liquid is 20× water's (0.02 Pa s) to damp the slosh:
// inviscid, the column sloshed with the reservoir and had not settled in 40 ms (+44.8%
// as a 20–40 ms mean). The plates are 10 voxels thick: thinner than twice the
// contact-angle depth, the continuation from the plate's outer face (a reservoir level
// lower) cut off the slot's (3 voxels at 5 cells: +30.3% against +18.8% with 10).
// Measured 2026-12-18 with the ghosts' shear corrected for the meniscus's curvature
// (levelset/fluid_sdf.h, δ = ½ voxel) and stage 4 written back into the solid only: 10
// cells settled from 50 ms on at 1.030–1.046 mm, the 80–160 ms mean 1.035 mm, −0.3% (the
// issue's 5%); 5 cells the 125–250 ms mean 1.025 mm, −1.2% (END 0.25); 20 cells (6013675,
// END 0.16, 112 minutes shared) 1.038 mm, −0.0%. With δ 0.3 and the
// write-back into the liquid beside the wall +0.9% and −0.4%; before the correction
// +3.1% and +16.2% (the meniscus too
// wetting, test_slot_meniscus.cpp); +6.4% at 10 before the curvature fit's quartic,
// +14.8% before the contact-angle stage's Newton step. docs/validation.md.
// CAPILLARY_RISE_STUDY=1 runs it; CAPILLARY_RISE_THETA (degrees, 45), CAPILLARY_RISE_CELLS
// (10), CAPILLARY_RISE_VISCOSITY (Pa s, 0.02), CAPILLARY_RISE_PLATE (voxels, 10),
// CAPILLARY_RISE_GHOST_OFFSET (voxels, the scene default ½) and CAPILLARY_RISE_END (s, 0.1;
// the mean is over its second half) vary it.
TEST(CapillaryRise, JurinHeightBetweenPlates) {
    if (!std::getenv("CAPILLARY_RISE_STUDY")) GTEST_SKIP() << "set CAPILLARY_RISE_STUDY=1";
    const double theta = test::numberFromEnv("CAPILLARY_RISE_THETA", 45), gap = 0.001;
    const double jurin = 2 * kSigma * std::cos(theta * M_PI / 180) / (kRho * kG * gap);
    const double cells = test::numberFromEnv("CAPILLARY_RISE_CELLS", 10);
    const double mu = test::numberFromEnv("CAPILLARY_RISE_VISCOSITY", 0.02);
    const double end = test::numberFromEnv("CAPILLARY_RISE_END", 0.1);
    const Rise r = riseBetweenPlates(theta, gap, cells, mu, end, 0.5 * end);
    const double h = r.column - r.outside;
    std::printf("capillary rise theta %.0f deg, gap %.1f mm, %.0f cells across, viscosity %g Pa s: mean "
                "column %.3f mm above the reservoir over the last %.0f ms (Jurin %.3f mm, %+.1f%%)\n",
                theta, gap * 1e3, cells, mu, h * 1e3, 0.5 * end * 1e3, jurin * 1e3, 100 * (h / jurin - 1));
    EXPECT_NEAR(h, jurin, 0.05 * jurin);
}

}  // namespace
}  // namespace capillary
