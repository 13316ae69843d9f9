// Viscous damping of the l = 2 drop oscillation: Lamb's decay time.
//
// Reference (Lamb 1932, §355): viscosity damps the l = 2 mode of a free drop as
// exp(−t/τ), τ = ρR²/((l − 1)(2l + 1)μ) = ρR²/(5μ), for small Ohnesorge number
// Oh = μ/√(ρσR). The drop of test_oscillating_drop.cpp (R = 2 mm water, σ = 0.072 N/m,
// a 5% l = 2 deformation, one octant with free-slip symmetry walls) at R/dx = 12 with
// μ = 0.017 and 0.068 Pa·s: τ = 47 and 12 ms against the Rayleigh period 23.4 ms,
// Oh = 0.045 and 0.18. The amplitude is the
// drop's quadrupole moment Q = ∫ (y² − (x² + z²)/2) dV at its extremes: t = 0 and the
// next two (half a period apart); ln |Q| against t is fitted by least squares.
//
// The measured decay adds a numerical damping (the particle surface and transfers) to
// the viscous one, and the inviscid drop cannot measure it alone at this resolution (its
// quadrupole drifts oblate instead of oscillating about zero: the surface-tension gap of
// issue 7). The numerical part does not depend on μ (measured: rate − Lamb = 7.7, 9.7,
// 8.3 1/s at μ = 0.017, 0.034, 0.068 Pa·s), so the test runs two viscosities and asserts
// the viscous part through the slope: d(rate)/dμ within 10% of Lamb's 5/(ρR²) (measured
// +1.0%: 1263 against 1250 1/(Pa·s²)), and the numerical part at most a third of Lamb's
// rate at the larger μ (measured 8.3 of 85 1/s).
//
// Run with central-difference curvature (fluid.curvature.fit_radius: 0), not the default
// paraboloid fit, and that is an open fault, not a choice of convenience. With the fit
// (2026-12-17) the inviscid drop does oscillate cleanly about zero — extremes |Q|/Q0 =
// 1, 0.782, 0.683, 0.565, 0.493 at 0, 12, 24, 36, 48 ms: a numerical damping of ~15 1/s,
// measurable at last — and subtracting it, the viscous part is 63 1/s against Lamb's 85
// at μ = 0.068 (−26%) and 15 against 21 at μ = 0.017 (−30%); the slope asserted here
// reads −30% (871 against 1250). Central differences give the slope within 1% but their
// inviscid drop does not oscillate, so their decomposition cannot be checked: the noise
// of their κ damps too, possibly in a μ-dependent way that hid an under-damping of the
// viscous step at R/dx = 12. Which of the two is right is not settled (README,
// limitations).
#include "drop_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace capillary;

namespace {

constexpr double kR = 0.002;

// The quadrupole moment ∫ (y² − (x² + z²)/2) dV of the liquid in the octant (m⁵), cells
// weighted by clamp(½ − φf/dx, 0, 1): zero for a sphere, proportional to the l = 2
// amplitude for small deformations, and an integral, so far less noisy than the drop's
// radius along one axis.
double quadrupole(const Simulation& sim) {
    const GridGeometry& g = sim.geometry();
    const double dx = g.dx();
    auto weight = [&](const openvdb::Coord& c, double f) {
        const openvdb::Vec3d x = g.cellCenter(c);
        return f * (x[1] * x[1] - 0.5 * (x[0] * x[0] + x[2] * x[2]));
    };
    double q = 0;
    for (auto it = sim.fluidSdf().cbeginValueOn(); it; ++it)
        if (g.insideDomain(it.getCoord()))
            q += weight(it.getCoord(), std::clamp(0.5 - *it / dx, 0.0, 1.0));
    for (auto it = sim.fluidSdf().cbeginValueOff(); it; ++it) {  // the inside, beyond the band
        if (*it >= 0) continue;
        openvdb::CoordBBox box;
        it.getBoundingBox(box);
        for (auto c = box.begin(); c != box.end(); ++c)
            if (g.insideDomain(*c)) q += weight(*c, 1.0);
    }
    return q * dx * dx * dx;
}

// Fitted decay rate (1/s) of the l = 2 quadrupole at viscosity mu, R/dx = 12.
double decayRate(double mu) {
    const double dx = kR / 12;
    const double rayleigh = 2 * M_PI * std::sqrt(test::kWaterRho * kR * kR * kR / (8 * test::kWaterSigma));
    const double lamb = 5 * mu / (test::kWaterRho * kR * kR);  // 1/τ
    Simulation sim(test::sceneFrom(
        test::octantScene(1.6 * kR, dx,
                          fmt::format("    - sphere: {{center: [0, {}, 0], radius: {}}}",
                                      0.1 * kR, 0.95258 * kR)),
        {fmt::format("fluid.viscosity={}", mu), "domain.walls=free_slip", "fluid.curvature.fit_radius=0"}));
    std::vector<double> t{0}, q{quadrupole(sim)};
    while (sim.time() < 1.1 * rayleigh) {
        test::runSubsteps(sim, 1);
        t.push_back(sim.time());
        q.push_back(quadrupole(sim));
    }
    // Extremes: t = 0, then the largest |Q| of each half period after a sign change.
    std::vector<double> te{t[0]}, le{std::log(std::abs(q[0]))};
    size_t i = 1;
    for (int k = 0; k < 2; ++k) {
        while (i < q.size() && q[i] * q[i - 1] > 0) ++i;  // next zero crossing
        size_t best = i;
        for (size_t j = i; j < q.size() && (j == i || q[j] * q[i] > 0); ++j)
            if (std::abs(q[j]) > std::abs(q[best])) best = j;
        if (best >= q.size()) {
            ADD_FAILURE() << "the drop did not oscillate";
            return std::nan("");
        }
        te.push_back(t[best]);
        le.push_back(std::log(std::abs(q[best])));
        i = best + 1;
    }
    double mt = 0, ml = 0, sxy = 0, sxx = 0;
    for (size_t k = 0; k < te.size(); ++k) mt += te[k] / te.size(), ml += le[k] / te.size();
    for (size_t k = 0; k < te.size(); ++k)
        sxy += (te[k] - mt) * (le[k] - ml), sxx += (te[k] - mt) * (te[k] - mt);
    const double rate = -sxy / sxx;
    std::printf("l = 2 drop, mu = %.3g Pa s, R/dx = 12 (Oh %.3f): extremes at %.1f, %.1f, %.1f ms "
                "(|Q|/Q0 1, %.3f, %.3f); decay rate %.1f 1/s vs Lamb %.1f (%+.1f%%), %lld "
                "substeps\n",
                mu, mu / std::sqrt(test::kWaterRho * test::kWaterSigma * kR), 1e3 * te[0],
                1e3 * te[1], 1e3 * te[2], std::exp(le[1] - le[0]), std::exp(le[2] - le[0]), rate,
                lamb, 100 * (rate / lamb - 1), static_cast<long long>(sim.step()));
    return rate;
}

}  // namespace

TEST(ViscousDrop, LambDecayTime) {
    const double mu1 = 0.017, mu2 = 0.068;
    const double r1 = decayRate(mu1), r2 = decayRate(mu2);
    const double lambSlope = 5 / (test::kWaterRho * kR * kR);  // d(1/τ)/dμ
    const double slope = (r2 - r1) / (mu2 - mu1);
    const double numerical = r2 - lambSlope * mu2;
    std::printf("viscous part: d(rate)/d(mu) %.0f vs Lamb %.0f 1/(Pa s^2) (%+.1f%%); numerical "
                "damping %.1f 1/s (%.0f%% of Lamb's rate at mu = %g)\n",
                slope, lambSlope, 100 * (slope / lambSlope - 1), numerical,
                100 * numerical / (lambSlope * mu2), mu2);
    EXPECT_NEAR(slope / lambSlope, 1.0, 0.10);
    EXPECT_LT(std::abs(numerical), lambSlope * mu2 / 3);
}
