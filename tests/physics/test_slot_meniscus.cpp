// The meniscus in a slot without gravity (issue 6): liquid between vertical plates a
// gap w apart, wall contact angle θ, settles with a free surface that is a circular arc
// of radius w / (2 cos θ) meeting both plates at θ — Young's angle and Laplace's
// pressure with nothing else acting. It isolates the contact angle on a vertical wall
// under a concave surface from the capillary rise's gravity and reservoir
// (test_capillary_rise.cpp): Jurin's height is 2σ cos θ / (ρ g w) for the angle this
// meniscus settles at. Half the slot is simulated (x = 0 the symmetry plane between the
// plates), 4 voxels deep in z between free-slip walls (a 2-D slot); the plate is a box
// collider 20 voxels thick (a solid thinner than twice the contact-angle depth is
// continued from both faces, which meet inside it: README, limitations).
//
// 10 cells across the gap, 30 ms, μ 0.02 Pa s to settle it. The ghosts are sheared for
// the meniscus's curvature (δ = ½ voxel, levelset/fluid_sdf.h): sheared at θ itself the
// surface a fraction of a voxel outside the particle cloud meets the wall at another
// angle when it is curved (docs/method-notes.md, "The ghosts' shear corrected for
// curvature"). The same meniscus from capillary-run's frames, at 10 and 20 cells and two
// offsets δ: `scripts/verify.py --full slot-meniscus`. Asserted: the arc within 3° (at
// 30° a radius of 5.8 voxels), the pressure's angle within 6°.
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

// Height (m) of the highest φf crossing in cell column i, averaged over z.
double columnHeight(const Simulation& sim, int i) {
    double sum = 0;
    int n = 0;
    for (int k = 0; k < sim.geometry().cells()[2]; ++k) {
        const double h = test::surfaceHeightInColumn(sim, i, k);
        if (std::isfinite(h)) sum += h, ++n;
    }
    return n ? sum / n : std::nan("");
}

// The radius of the arc h(x) = h0 + R − √(R² − x²) (centred on the symmetry plane)
// closest in least squares to the heights h[i] at x[i]: h0 eliminated, R by a scan.
double arcRadius(const std::vector<double>& x, const std::vector<double>& h) {
    double best = INFINITY, bestR = NAN;
    const double xmax = x.back();
    for (double r = 1.001 * xmax; r < 100 * xmax; r *= 1.0005) {
        std::vector<double> f(x.size());
        double h0 = 0;
        for (size_t i = 0; i < x.size(); ++i) {
            f[i] = r - std::sqrt(r * r - x[i] * x[i]);
            h0 += h[i] - f[i];
        }
        h0 /= double(x.size());
        double e = 0;
        for (size_t i = 0; i < x.size(); ++i) e += std::pow(h[i] - f[i] - h0, 2);
        if (e < best) best = e, bestR = r;
    }
    return bestR;
}

struct Meniscus {
    double apparentAngle, pressureAngle;
};

// The half slot at `cells` across the gap w = 1 mm; the time mean of the column heights
// over the second half of `end`, and the liquid's pressure at the end. `overrides` are
// scene keys set on top (key=value, as capillary-run's --set).
Meniscus settle(double theta, double cells, double end,
                const std::vector<std::string>& overrides = {}) {
    const double gap = 0.001, dx = gap / cells, half = 0.5 * gap, plate = 20 * dx;
    const std::string yaml = fmt::format(R"(
domain: {{min: [0, 0, 0], max: [{0}, 0.002, {1}], dx: {2}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  surface_tension: {3}
  viscosity: 0.02
  bodies:
    - box: {{min: [0, 0, 0], max: [{4}, 0.001, {1}]}}
colliders:
  - box: {{min: [{4}, -0.001, -0.001], max: [{5}, 0.004, {6}], contact_angle: {7}}}
)",
                                         half + plate, 4 * dx, dx, test::kWaterSigma, half,
                                         half + plate + 0.001, 4 * dx + 0.001, theta);
    Simulation sim(test::sceneFrom(yaml, overrides));
    const int columns = int(std::lround(half / dx));
    std::vector<double> x(columns), h(columns, 0.0);
    for (int i = 0; i < columns; ++i) x[i] = (i + 0.5) * dx;
    int samples = 0;
    test::runUntil(sim, end, [&](const SubstepStats& s) {
        if (s.time < 0.5 * end) return;
        for (int i = 0; i < columns; ++i) h[i] += columnHeight(sim, i);
        ++samples;
    });
    for (double& v : h) v /= samples;
    const double r = arcRadius(x, h);
    // The liquid's pressure, uniform at rest: −σ/R of the arc the pressure balances.
    const double p = test::meanPressureWithin(sim, 0.3 * half, openvdb::Vec3d(0, 0.5e-3, 0));
    Meniscus m;
    m.apparentAngle = std::acos(std::min(1.0, half / r)) * 180 / M_PI;
    m.pressureAngle = std::acos(std::min(1.0, -p * half / test::kWaterSigma)) * 180 / M_PI;
    std::string set;
    for (const std::string& o : overrides) set += " " + o;
    std::printf(
        "slot meniscus theta %.0f deg, %.0f cells across 1 mm, no gravity%s: arc radius %.4f mm "
        "(exact %.4f), apparent angle %.2f deg; liquid pressure %.1f Pa (exact %.1f), "
        "its angle %.2f deg\n",
        theta, cells, set.c_str(), r * 1e3, half / std::cos(theta * M_PI / 180) * 1e3,
        m.apparentAngle, p, -test::kWaterSigma * std::cos(theta * M_PI / 180) / half,
        m.pressureAngle);
    return m;
}

TEST(SlotMeniscus, FortyFiveDegreesIsAnArcMeetingThePlatesAtTheContactAngle) {
    const Meniscus m = settle(45, 10, 0.03);
    EXPECT_NEAR(m.apparentAngle, 45, 3);
    EXPECT_NEAR(m.pressureAngle, 45, 6);
}

TEST(SlotMeniscus, SixtyDegreesIsAnArcMeetingThePlatesAtTheContactAngle) {
    const Meniscus m = settle(60, 10, 0.03);
    EXPECT_NEAR(m.apparentAngle, 60, 3);
    EXPECT_NEAR(m.pressureAngle, 60, 6);
}

TEST(SlotMeniscus, ThirtyDegreesIsAnArcMeetingThePlatesAtTheContactAngle) {
    const Meniscus m = settle(30, 10, 0.03);
    EXPECT_NEAR(m.apparentAngle, 30, 3);
    EXPECT_NEAR(m.pressureAngle, 30, 6);
}

}  // namespace
}  // namespace capillary
