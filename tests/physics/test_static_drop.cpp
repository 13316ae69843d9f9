// A static drop: Laplace's pressure jump 2σ/R and the spurious currents.
//
// Reference: a drop of radius R at rest, no gravity, holds p_inside − p_outside = 2σ/R
// (Laplace); the air is at p = 0 in this free-surface solver. R = 2 mm water (2σ/R = 72 Pa).
// The jump is the mean pressure over the cells within R/2 of the centre, averaged over
// substeps 101-200 (the particle SDF's noise makes single substeps scatter by ~5%).
// Tolerances (issue 7): within 5% at R/dx = 8 and within 2% at R/dx = 16.
// Spurious currents: U* = |u|max √(ρD/σ) after 200 substeps, printed; asserted only to stay
// below 1 (a FLIP solver whose curvature comes from a particle SDF sits near 0.1-10; the
// best VOF codes reach round-off), so that a blow-up fails. docs/surface-tension.md §4 has
// the resolution and time-step study.
#include "drop_util.h"

#include <gtest/gtest.h>

using namespace capillary;

namespace {

struct StaticDropResult {
    double jump = 0, surfaceRadius = 0, uStar = 0;
};

StaticDropResult runStaticDrop(double R, double cellsPerRadius) {
    const double dx = R / cellsPerRadius;
    Simulation sim(test::sceneFrom(test::octantScene(
        1.5 * R, dx, fmt::format("    - sphere: {{center: [0, 0, 0], radius: {}}}", R))));
    StaticDropResult r;
    int n = 0;
    test::runSubsteps(sim, 200, [&](const SubstepStats& s) {
        if (s.step <= 100) return;
        r.jump += test::meanPressureWithin(sim, 0.5 * R);
        r.surfaceRadius += test::volumeRadius(s.volume);
        ++n;
    });
    r.jump /= n;
    r.surfaceRadius /= n;
    r.uStar = test::spuriousCurrent(sim.maxParticleSpeed(), 2 * R);
    return r;
}

void check(double cellsPerRadius, double tolerance) {
    const double R = 0.002, expected = 2 * test::kWaterSigma / R;
    const StaticDropResult r = runStaticDrop(R, cellsPerRadius);
    std::printf(
        "R/dx = %g: jump %.2f Pa vs 2 sigma/R = %.2f Pa (%+.2f%%); surface radius "
        "%.4f mm (2 sigma/R_surface = %.2f Pa); U* = %.3g after 200 substeps\n",
        cellsPerRadius, r.jump, expected, 100 * (r.jump / expected - 1), 1e3 * r.surfaceRadius,
        2 * test::kWaterSigma / r.surfaceRadius, r.uStar);
    EXPECT_NEAR(r.jump / expected, 1.0, tolerance);
    EXPECT_LT(r.uStar, 1.0);
}

}  // namespace

TEST(StaticDrop, LaplacePressureWithinFivePercentAtEightCellsPerRadius) { check(8, 0.05); }

TEST(StaticDrop, LaplacePressureWithinTwoPercentAtSixteenCellsPerRadius) { check(16, 0.02); }

// The paraboloid fit (fluid.curvature.fit_radius, default 2) against central differences
// of φf (fit_radius 0; levelset/curvature.h). Reference: the same octant drop, R/dx = 8,
// 400 substeps, both ways. Expected (docs/surface-tension.md §2, "Why not central
// differences of φf" and "The paraboloid fit"): the differences' κ scatters with the
// particle surface's bumps and drives spurious currents U* ≈ 0.5–0.9, the fit's ≈ 0.03–0.05, and the kinetic energy decays with the fit.
// Asserted: U* over substeps 201-400 at least 3× lower with the fit, its late
// kinetic-energy peak below its early one, its jump within issue 7's 5%.
TEST(StaticDrop, FittedCurvatureQuietsSpuriousCurrents) {
    const double R = 0.002, dx = R / 8, expected = 2 * test::kWaterSigma / R;
    const std::string yaml = test::octantScene(
        1.5 * R, dx, fmt::format("    - sphere: {{center: [0, 0, 0], radius: {}}}", R));
    struct Run {
        double uStar = 0, earlyKe = 0, lateKe = 0, jump = 0;
    };
    auto run = [&](int radius) {
        Simulation sim(
            test::sceneFrom(yaml, {fmt::format("fluid.curvature.fit_radius={}", radius)}));
        Run r;
        int n = 0;
        test::runSubsteps(sim, 400, [&](const SubstepStats& s) {
            if (s.step <= 200) {
                r.earlyKe = std::max(r.earlyKe, s.kineticEnergy);
                return;
            }
            r.lateKe = std::max(r.lateKe, s.kineticEnergy);
            r.uStar = std::max(r.uStar, test::spuriousCurrent(s.maxSpeed, 2 * R));
            r.jump += test::meanPressureWithin(sim, 0.5 * R);
            ++n;
        });
        r.jump /= n;
        return r;
    };
    const Run differences = run(0), fitted = run(2);
    std::printf(
        "R/dx = 8, substeps 201-400: U* max %.3f differences, %.3f fitted; late/early KE "
        "peak %.2f differences, %.2f fitted; jump %+.2f%% differences, %+.2f%% fitted\n",
        differences.uStar, fitted.uStar, differences.lateKe / differences.earlyKe,
        fitted.lateKe / fitted.earlyKe, 100 * (differences.jump / expected - 1),
        100 * (fitted.jump / expected - 1));
    EXPECT_LT(3 * fitted.uStar, differences.uStar);
    EXPECT_LT(fitted.lateKe, fitted.earlyKe);
    EXPECT_NEAR(fitted.jump / expected, 1.0, 0.05);
}

// The same drop whole, in the middle of the domain (no symmetry planes), the jump around
// the fluid cells' centroid (the drop may drift). Tolerances (issue 7): 5% at R/dx = 8 and
// 2% at 16. Measured 2026-12-17 with the fitted curvature at capillary_cfl 1: +3.5% and
// +1.2% (central differences read +7.7% and +13.9%: the particle surface's bumps biased
// their κ).
void checkWholeDrop(double cellsPerRadius, double tolerance) {
    const double R = 0.002, dx = R / cellsPerRadius, expected = 2 * test::kWaterSigma / R;
    Simulation sim(test::sceneFrom(test::dropScene(
        -1.5 * R, 1.5 * R, dx, fmt::format("    - sphere: {{center: [0, 0, 0], radius: {}}}", R))));
    double jump = 0;
    int n = 0;
    test::runSubsteps(sim, 200, [&](const SubstepStats& s) {
        if (s.step <= 100) return;
        jump += test::meanPressureWithin(sim, 0.5 * R, test::fluidCellCentroid(sim));
        ++n;
    });
    jump /= n;
    std::printf("whole drop R/dx = %g: jump %.2f Pa vs 2 sigma/R = %.2f Pa (%+.2f%%); U* = %.3g\n",
                cellsPerRadius, jump, expected, 100 * (jump / expected - 1),
                test::spuriousCurrent(sim.maxParticleSpeed(), 2 * R));
    EXPECT_NEAR(jump / expected, 1.0, tolerance);
}

TEST(StaticDrop, WholeDropLaplacePressureWithinFivePercentAtEightCellsPerRadius) {
    checkWholeDrop(8, 0.05);
}

TEST(StaticDrop, WholeDropLaplacePressureWithinTwoPercentAtSixteenCellsPerRadius) {
    checkWholeDrop(16, 0.02);
}
