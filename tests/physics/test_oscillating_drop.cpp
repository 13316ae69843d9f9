// The l = 2 oscillation of a free drop: Rayleigh's period.
//
// Reference (Rayleigh 1879, inviscid, air density neglected): a drop of radius R deformed
// in its l = 2 mode oscillates with period T = 2π √(ρR³/(8σ)); R = 2 mm water: 23.4 ms.
// The drop starts at rest as the union of two spheres of radius 0.9526 R whose centres
// are ±0.1 R apart along y (volume 4/3 πR³; polar radius 1.053 R, equatorial 0.947 R:
// a 5% deformation, mostly l = 2). The deformation polar − equatorial radius (φf = 0
// crossings along y and x) is recorded every substep for 2.6 Rayleigh periods and fitted
// by least squares with m + e^(−γt) (a cos ωt + b sin ωt) (ω and γ scanned, the rest
// linear); the period is 2π/ω, the observed (damped) one. Tolerance (issue 7): 5% at
// R/dx = 16. Measured 2026-12-17 with the fit's quartic (levelset/curvature.h): +4.44%,
// γ/ω = 0.021 (927 substeps). The earlier timing — twice the mean spacing of the
// crossings of the run's mean over 1.4 periods — was biased by the mean of a partial
// period and read 0.8% longer: +5.22% with the quartic, +4.43% without it (where this fit
// reads +3.63%). The quartic lengthens the period because the paraboloid alone, biased
// by +c κ²·κ, responded to a perturbation δκ with (1 + 3c κ²) δκ: a mode 1.7% too stiff
// at R/dx = 16, which hid part of the rest of the solver's error.
#include "drop_util.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

using namespace capillary;

namespace {

struct DampedCosine {
    double omega = 0, gamma = 0;
};

// The (ω, γ) of m + e^(−γt)(a cos ωt + b sin ωt) closest to d(t) in least squares, ω
// scanned over [0.8, 1.2] ω0 in steps of 0.0005 ω0 and γ over [0, 0.4] ω0 in 0.01 ω0.
DampedCosine fitDampedCosine(const std::vector<double>& t, const std::vector<double>& d,
                             double omega0) {
    DampedCosine best;
    double bestResidual = INFINITY;
    const size_t n = t.size();
    for (int ig = 0; ig <= 40; ++ig) {
        const double gamma = 0.01 * ig * omega0;
        for (int iw = 0; iw <= 800; ++iw) {
            const double omega = (0.8 + 0.0005 * iw) * omega0;
            Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
            Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
            double dd = 0;
            for (size_t i = 0; i < n; ++i) {
                const double e = std::exp(-gamma * t[i]);
                const Eigen::Vector3d b(1, e * std::cos(omega * t[i]), e * std::sin(omega * t[i]));
                A += b * b.transpose();
                rhs += d[i] * b;
                dd += d[i] * d[i];
            }
            const Eigen::Vector3d x = A.ldlt().solve(rhs);
            const double residual = dd - x.dot(rhs);  // |d − Bx|² at the normal equations' solution
            if (residual < bestResidual) bestResidual = residual, best = {omega, gamma};
        }
    }
    return best;
}

}  // namespace

TEST(OscillatingDrop, RayleighPeriodWithinFivePercentAtSixteenCellsPerRadius) {
    const double R = 0.002, dx = R / 16;
    const double rayleigh =
        2 * M_PI * std::sqrt(test::kWaterRho * R * R * R / (8 * test::kWaterSigma));
    // In the octant the sphere at +0.1 R and its mirror image across y = 0 form the union.
    Simulation sim(test::sceneFrom(test::octantScene(
        1.6 * R, dx,
        fmt::format("    - sphere: {{center: [0, {}, 0], radius: {}}}", 0.1 * R, 0.95258 * R))));
    std::vector<double> t, d;
    while (sim.time() < 2.6 * rayleigh) {
        test::runSubsteps(sim, 1);
        t.push_back(sim.time());
        d.push_back(test::surfaceExtent(sim, 1) - test::surfaceExtent(sim, 0));
    }
    const DampedCosine fit = fitDampedCosine(t, d, 2 * M_PI / rayleigh);
    const double period = 2 * M_PI / fit.omega;
    std::printf(
        "R/dx = 16: initial deformation %.3f R; period %.2f ms vs Rayleigh %.2f ms (%+.2f%%), "
        "damping gamma/omega %.3f, %lld substeps\n",
        d.front() / R, 1e3 * period, 1e3 * rayleigh, 100 * (period / rayleigh - 1),
        fit.gamma / fit.omega, static_cast<long long>(sim.step()));
    const double w = fit.omega * rayleigh / (2 * M_PI);
    EXPECT_TRUE(w > 0.801 && w < 1.199) << "the fit reached its scan's edge: omega/omega0 = " << w;
    EXPECT_NEAR(period / rayleigh, 1.0, 0.05);
}
