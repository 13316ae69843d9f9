// Viscous damping of the l = 2 drop oscillation against the exact linear normal mode.
//
// Reference: a free viscous drop's l = 2 mode decays as exp(−βt) and oscillates at ω,
// s = −β + iω the root of the characteristic equation of the full linear problem
// (Chandrasekhar 1959; viscous_drop_modes.h). Lamb's β = (l − 1)(2l + 1)μ/(ρR²) =
// 5μ/(ρR²) is its small-Ohnesorge limit, Oh = μ/√(ρσR), and overestimates β by a
// relative amount growing as √Oh: here (R = 2 mm, ρ = 1000, σ = 0.072) β = 18.76 1/s at
// μ = 0.017 Pa·s (Oh 0.045; Lamb 21.25, −11.7%) and 64.60 1/s at μ = 0.068 (Oh 0.18;
// Lamb 85.0, −24.0%), with periods 23.63 and 24.79 ms (Rayleigh 23.42).
//
// The drop of test_oscillating_drop.cpp (a 5% l = 2 deformation, one octant with
// free-slip symmetry walls) at R/dx = 12, default curvature and time step. The amplitude
// is the drop's quadrupole moment Q = ∫ (y² − (x² + z²)/2) dV at its extremes: t = 0 and
// the next two (half a period apart); ln |Q| against t is fitted by least squares.
//
// The measured decay adds a numerical damping (the particle surface and the transfers)
// to the viscous one: the same drop without viscosity decays at 9.5 1/s (R/dx 12; 7.4 at
// 16). It is nearly independent of μ (measured 2026-12-17: rates 24.3, 40.3, 71.1 1/s at
// μ = 0.017, 0.034, 0.068 against exact 18.8, 35.0, 64.6), so the test runs two
// viscosities and asserts the viscous part through the slope: d(β)/dμ within 10% of the
// exact one, (64.60 − 18.76)/0.051 = 899 1/(Pa·s²) (measured 909, +1.1%; Lamb's slope
// 1250 would be 39% off), the rate at μ = 0.068 within 20% of the exact one (measured
// 71.1, +10%), and the time of the third extreme within 5% of the exact period (measured
// 24.3 and 25.0 ms: +2.8%, +0.8%). 37 s for the two runs.
//
// History: with central-difference curvature (fit_radius 0, before 2026-12-17) the slope
// read 1263, Lamb's to 1%, but that drop did not oscillate cleanly without viscosity and
// the agreement was with the wrong reference; with the paraboloid fit the slope reads the
// exact theory's.
#include "drop_util.h"
#include "viscous_drop_modes.h"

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

struct Decay {
    double rate;          // fitted β (1/s)
    double thirdExtreme;  // time of the extreme one period after t = 0 (s)
};

// Fitted decay of the l = 2 quadrupole at viscosity mu, R/dx = 12.
Decay measureDecay(double mu) {
    const double dx = kR / 12;
    const test::DropMode exact =
        test::viscousDropMode(2, kR, test::kWaterRho, mu, test::kWaterSigma);
    const double lamb = 5 * mu / (test::kWaterRho * kR * kR);
    Simulation sim(test::sceneFrom(
        test::octantScene(1.6 * kR, dx,
                          fmt::format("    - sphere: {{center: [0, {}, 0], radius: {}}}", 0.1 * kR,
                                      0.95258 * kR)),
        {fmt::format("fluid.viscosity={}", mu), "domain.walls=free_slip"}));
    std::vector<double> t{0}, q{quadrupole(sim)};
    while (sim.time() < 1.2 * exact.period()) {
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
            return {std::nan(""), std::nan("")};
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
    std::printf(
        "l = 2 drop, mu = %.3g Pa s, R/dx = 12 (Oh %.3f): extremes at %.1f, %.1f, %.1f ms "
        "(|Q|/Q0 1, %.3f, %.3f; exact period %.2f ms); decay rate %.1f 1/s vs exact %.2f "
        "(%+.1f%%; Lamb %.1f), %lld substeps\n",
        mu, mu / std::sqrt(test::kWaterRho * test::kWaterSigma * kR), 1e3 * te[0], 1e3 * te[1],
        1e3 * te[2], std::exp(le[1] - le[0]), std::exp(le[2] - le[0]), 1e3 * exact.period(), rate,
        exact.decayRate, 100 * (rate / exact.decayRate - 1), lamb,
        static_cast<long long>(sim.step()));
    return {rate, te[2]};
}

}  // namespace

TEST(ViscousDrop, DecayFollowsTheExactNormalMode) {
    const double mu1 = 0.017, mu2 = 0.068;
    const test::DropMode e1 = test::viscousDropMode(2, kR, test::kWaterRho, mu1, test::kWaterSigma);
    const test::DropMode e2 = test::viscousDropMode(2, kR, test::kWaterRho, mu2, test::kWaterSigma);
    const Decay d1 = measureDecay(mu1), d2 = measureDecay(mu2);
    const double exactSlope = (e2.decayRate - e1.decayRate) / (mu2 - mu1);
    const double slope = (d2.rate - d1.rate) / (mu2 - mu1);
    std::printf(
        "viscous part: d(rate)/d(mu) %.0f vs exact %.0f 1/(Pa s^2) (%+.1f%%; Lamb %.0f); "
        "numerical damping %.1f 1/s at mu = %g (%.0f%% of the exact rate)\n",
        slope, exactSlope, 100 * (slope / exactSlope - 1), 5 / (test::kWaterRho * kR * kR),
        d2.rate - e2.decayRate, mu2, 100 * (d2.rate / e2.decayRate - 1));
    EXPECT_NEAR(slope / exactSlope, 1.0, 0.10);
    EXPECT_NEAR(d2.rate / e2.decayRate, 1.0, 0.20);
    EXPECT_NEAR(d1.thirdExtreme / e1.period(), 1.0, 0.05);
    EXPECT_NEAR(d2.thirdExtreme / e2.period(), 1.0, 0.05);
}
