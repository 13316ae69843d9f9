// A puddle under gravity (issue 6): the contact angle held against a hydrostatic load.
// The sessile drops (test_sessile_drop.cpp) rest without gravity, where nothing but the
// angle shapes the contact line's neighbourhood; here gravity presses a wide 2-D ridge of
// liquid flat on a plate with contact angle θ, and its flat top stands at
//
//     H = 2 l_c sin(θ/2),   l_c = √(σ / (ρ g)),
//
// whatever its width: integrating Young–Laplace, σκ = ρ g (H − y), across the edge gives
// ρ g H² / 2 = σ (1 − cos θ) (de Gennes, Brochard-Wyart & Quéré, Capillarity and Wetting
// Phenomena, ch. 2, "gravity puddles"). The height reads the angle the wall imposes while
// the edge carries the puddle's weight: dH/H = ½ cot(θ/2) dθ, 2.1% per degree at 45°.
// A ridge of finite half-width has a curved top; `ridgeOfArea` integrates the exact 2-D
// shape for the simulated cross-section (the simulated ridges, 5 l_c in half-width, have
// their apex 1.25% below the flat-top formula at 45° and 0.9% at 90°).
//
// Half the ridge is simulated (x = 0 a free-slip symmetry plane), 4 voxels deep in z
// between free-slip walls (2-D: the fluid SDF is mirrored across them), the plate a box
// collider below y = 0. g = 72 m/s² makes l_c = 1 mm with water's σ and ρ; μ = 0.02 Pa s
// damps the ridge's sloshing (the shape at rest does not depend on μ).
#include "drop_util.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace capillary {
namespace {

constexpr double kSigma = test::kWaterSigma, kRho = test::kWaterRho;
constexpr double kCapillaryLength = 1e-3;                                     // m
constexpr double kG = kSigma / (kRho * kCapillaryLength * kCapillaryLength);  // 72 m/s²
constexpr double kHalfWidth = 5e-3;  // m, the initial half-width of the ridge
constexpr double kDeg = M_PI / 180;

double flatTopHeight(double theta) { return 2 * kCapillaryLength * std::sin(0.5 * theta); }

// A 2-D ridge at rest with contact angle θ and apex curvature κ0: the surface from the
// apex (x = 0, y = H), tangent angle φ, dφ/ds = κ0 + (H − y) / l_c²; the first integral
// cos φ = 1 − κ0 (H − y) − (H − y)² / (2 l_c²) puts φ = θ at y = 0 when
// H² / (2 l_c²) + κ0 H = 1 − cos θ. RK4 in arc length to φ = θ gives the half-width and
// the half cross-section ∫ y dx.
struct Ridge {
    double height = 0, halfWidth = 0, halfArea = 0;  // m, m, m²
    std::vector<std::array<double, 2>> profile;      // (x, y) from the apex to the plate

    // The surface's height at x (m; 0 beyond the edge), linear between the RK4 steps.
    double heightAt(double x) const {
        const auto it =
            std::lower_bound(profile.begin(), profile.end(), x,
                             [](const std::array<double, 2>& p, double v) { return p[0] < v; });
        if (it == profile.end()) return 0;
        if (it == profile.begin()) return (*it)[1];
        const auto& a = *(it - 1);
        const auto& b = *it;
        return a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]);
    }
};

Ridge ridgeWithApexCurvature(double theta, double kappa0) {
    const double lc2 = kCapillaryLength * kCapillaryLength;
    const double H =
        -kappa0 * lc2 + std::sqrt(kappa0 * kappa0 * lc2 * lc2 + 2 * lc2 * (1 - std::cos(theta)));
    using State = std::array<double, 4>;  // x, y, φ, ∫ y dx
    auto rate = [&](const State& s) {
        return State{std::cos(s[2]), -std::sin(s[2]), kappa0 + (H - s[1]) / lc2,
                     s[1] * std::cos(s[2])};
    };
    auto plus = [](State a, const State& b, double h) {
        for (int i = 0; i < 4; ++i) a[size_t(i)] += h * b[size_t(i)];
        return a;
    };
    State s{0, H, 0, 0};
    Ridge r;
    r.profile.push_back({0, H});
    const double ds = kCapillaryLength / 2000;
    for (int i = 0; i < 2000 * 100 && s[2] < theta; ++i) {
        const State k1 = rate(s), k2 = rate(plus(s, k1, ds / 2)), k3 = rate(plus(s, k2, ds / 2)),
                    k4 = rate(plus(s, k3, ds));
        for (int j = 0; j < 4; ++j)
            s[size_t(j)] +=
                ds / 6 * (k1[size_t(j)] + 2 * k2[size_t(j)] + 2 * k3[size_t(j)] + k4[size_t(j)]);
        r.profile.push_back({s[0], s[1]});
    }
    r.height = H;
    r.halfWidth = s[0];
    r.halfArea = s[3];
    return r;
}

// The ridge at rest of half cross-section `halfArea` (m²): bisection on log κ0 (the area
// falls as the apex curvature grows).
Ridge ridgeOfArea(double theta, double halfArea) {
    double lo = std::log(1e-9 / kCapillaryLength), hi = std::log(1e3 / kCapillaryLength);
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (ridgeWithApexCurvature(theta, std::exp(mid)).halfArea > halfArea ? lo : hi) = mid;
    }
    return ridgeWithApexCurvature(theta, std::exp(0.5 * (lo + hi)));
}

// The simulated half-ridge: a box of liquid kHalfWidth wide and H − l_c² sin θ / kHalfWidth
// tall — the area whose ridge at rest has its contact line where the box's edge stands,
// so that the edge's corner has only to slump into the top, not the line to travel (a box
// of height H puts the line 0.92 mm short of its rest at 45°, which the slip-limited
// line then creeps across: 5 mm/s at 45 ms, the top still 2.7% high), released on the
// plate at θ, to `end`; the mean over the last `window` seconds.
struct PuddleRun {
    double theta = 0, dx = 0, halfArea = 0;  // deg, m, m² (the level set's at the start)
    std::vector<double> columns;             // x (m) of the cell columns the top is read on
    double height = 0, edge = 0;  // m: mean top over x < half the width; the edge ½ voxel up
    double reference = 0, referenceEdge = 0, flatTop = 0;  // the ridge's, over the same columns
    double angle = 0;  // deg: the angle whose ridge of this area has the measured top
    double volumeDrift = 0, particleLoss = 0;
    double windowVolume = 0;  // the level set's mean volume over the window / at the start, − 1
    double wallSeconds = 0;
};

// The ridge's mean height over the cell columns at x ∈ `columns`.
double meanHeightOver(const Ridge& ridge, const std::vector<double>& columns) {
    double sum = 0;
    for (double x : columns) sum += ridge.heightAt(x);
    return sum / double(columns.size());
}

// The angle the puddle's top says its edge holds: the θ whose ridge of the same area
// stands, over the same columns, at the measured height (bisection; the height grows with θ).
double angleUnderLoad(const PuddleRun& r) {
    double lo = std::max(1.0, r.theta - 30), hi = std::min(179.0, r.theta + 30);
    for (int i = 0; i < 24; ++i) {
        const double mid = 0.5 * (lo + hi);
        (meanHeightOver(ridgeOfArea(mid * kDeg, r.halfArea), r.columns) < r.height ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// The reference itself: the wide ridge's height is the flat-top formula, and its
// half-width is (area + l_c² sin θ) / H — the edge's deficit below the flat top,
// ∫ (H − y) dx = l_c² ∫ cos φ d(cos φ) / sin φ over cos φ from cos θ to 1, is l_c² sin θ.
TEST(PuddleReference, WideRidgeStandsAtTwiceTheCapillaryLengthTimesSinHalfTheta) {
    const double lc = kCapillaryLength;
    for (double theta : {30.0, 45.0, 90.0}) {
        const double H = flatTopHeight(theta * kDeg), area = 10 * lc * H;
        const Ridge r = ridgeOfArea(theta * kDeg, area);
        EXPECT_NEAR(r.height, H, 1e-4 * H) << theta;
        EXPECT_NEAR(r.halfArea, area, 1e-6 * area) << theta;
        EXPECT_NEAR(r.halfWidth, (area + lc * lc * std::sin(theta * kDeg)) / H, 1e-3 * lc) << theta;
        // The profile the simulated top is read against: from the apex to the plate, its
        // area the ridge's.
        double integral = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i)
            integral += r.heightAt((i + 0.5) * r.halfWidth / n) * r.halfWidth / n;
        EXPECT_NEAR(r.heightAt(r.halfWidth), 0, 1e-3 * H) << theta;
        EXPECT_NEAR(integral, area, 1e-4 * area) << theta;
    }
    // The angle read back from a ridge's own mean height over a puddle's columns.
    PuddleRun probe;
    probe.theta = 45;
    probe.halfArea = 3e-6;
    for (int i = 0; i < 25; ++i) probe.columns.push_back((i + 0.5) * 1e-4);
    probe.height = meanHeightOver(ridgeOfArea(41 * kDeg, probe.halfArea), probe.columns);
    EXPECT_NEAR(angleUnderLoad(probe), 41.0, 0.01);
    // A narrow ridge (half-width ~ l_c / 2) is a circular arc: its top stands lower.
    const Ridge narrow = ridgeOfArea(45 * kDeg, 0.05 * kCapillaryLength * kCapillaryLength);
    EXPECT_LT(narrow.height, 0.6 * flatTopHeight(45 * kDeg));
}

// The edge: the φf crossing along the first cell row above the plate (z-mean), half a
// voxel above the contact line.
double contactLine(const Simulation& sim) {
    const GridGeometry& g = sim.geometry();
    auto acc = sim.fluidSdf().getConstAccessor();
    const int j = int(std::lround(-g.min()[1] / g.dx()));  // the row just above y = 0
    double sum = 0;
    int n = 0;
    for (int k = 0; k < g.cells()[2]; ++k)
        for (int i = g.cells()[0] - 2; i >= 0; --i) {
            const double a = acc.getValue(openvdb::Coord(i, j, k)),
                         b = acc.getValue(openvdb::Coord(i + 1, j, k));
            if (a < 0 && b >= 0) {
                sum += g.cellCenter(openvdb::Coord(i, j, k))[0] + g.dx() * a / (a - b);
                ++n;
                break;
            }
        }
    return n ? sum / n : std::nan("");
}

PuddleRun relaxPuddle(double thetaDeg, double cellsPerLength, double end, double window,
                      double viscosity, bool advancing = false) {
    const double theta = thetaDeg * kDeg, dx = kCapillaryLength / cellsPerLength;
    const double lc = kCapillaryLength, depth = 4 * dx;
    // `advancing`: the box as tall as the flat top, so that the line must advance to rest.
    const double h0 =
        flatTopHeight(theta) - (advancing ? 0 : lc * lc * std::sin(theta) / kHalfWidth);
    const std::string yaml =
        fmt::format(R"(
domain: {{min: [0, {0}, 0], max: [{1}, {2}, {3}], dx: {4}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, {5}, 0]
fluid:
  surface_tension: {6}
  viscosity: {12}
  bodies:
    - box: {{min: [0, 0, 0], max: [{7}, {8}, {3}]}}
colliders:
  - box: {{min: [-0.001, -0.001, -0.001], max: [{9}, 0.0, {10}], contact_angle: {11}}}
)",
                    -5 * dx, kHalfWidth + 2e-3, h0 + 1e-3, depth, dx, -kG, kSigma, kHalfWidth, h0,
                    kHalfWidth + 3e-3, depth + 0.001, thetaDeg, viscosity);
    const auto t0 = std::chrono::steady_clock::now();
    Simulation sim(test::sceneFrom(yaml));
    const double v0 = sim.fluidVolume(), n0 = double(sim.particles().size());
    const GridGeometry& g = sim.geometry();
    // The top is read on the columns with centres short of half the width (a quarter voxel
    // inside it, so that no centre sits on the bound).
    const double topReach = 0.5 * kHalfWidth - 0.25 * dx;
    PuddleRun r;
    r.theta = thetaDeg;
    r.dx = dx;
    int samples = 0;
    double nextPrint = 0;
    test::runUntil(sim, end, [&](const SubstepStats& s) {
        r.volumeDrift = std::max(r.volumeDrift, std::abs(s.volume - v0) / v0);
        r.particleLoss = std::max(r.particleLoss, 1 - double(s.particles) / n0);
        const bool sample = s.time >= end - window;
        if (!sample && s.time < nextPrint) return;
        const double top = test::meanSurfaceHeight(sim, 0, topReach);
        const double edge = contactLine(sim);
        if (s.time >= nextPrint) {
            std::printf("  t %.3f  top %.4f mm  edge %.3f mm\n", s.time, top * 1e3, edge * 1e3);
            nextPrint += 0.005;
        }
        if (!sample) return;
        r.height += top;
        r.edge += edge;
        r.windowVolume += s.volume / v0 - 1;
        ++samples;
    });
    if (samples == 0) throw std::runtime_error("the puddle's window holds no substep");
    r.height /= samples;
    r.edge /= samples;
    r.windowVolume /= samples;
    r.halfArea = v0 / depth;  // the level set's cross-section at the start
    for (int i = 0; g.cellCenter(openvdb::Coord(i, 0, 0))[0] <= topReach; ++i)
        r.columns.push_back(g.cellCenter(openvdb::Coord(i, 0, 0))[0]);  // meanSurfaceHeight's
    const Ridge ref = ridgeOfArea(theta, r.halfArea);
    r.reference = meanHeightOver(ref, r.columns);
    r.angle = angleUnderLoad(r);
    r.referenceEdge = ref.halfWidth - 0.5 * dx / std::tan(theta);  // the ridge half a voxel up
    r.flatTop = flatTopHeight(theta);
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "puddle theta %.0f deg, l_c/dx %.0f, mu %g Pa s: top (x < %.1f mm) %.4f mm over the last "
        "%.0f ms (the ridge of its area there %.4f mm, %+.2f%%: the edge holds %.2f deg; apex %.4f "
        "mm, "
        "flat top %.4f mm), "
        "edge half a voxel up %.3f mm (ridge %.3f mm), level-set volume %+.2f%% over the "
        "window (largest drift %.2f%%), particles lost %.2f%%, wall %.0f s\n",
        thetaDeg, cellsPerLength, viscosity, 0.5 * kHalfWidth * 1e3, r.height * 1e3, window * 1e3,
        r.reference * 1e3, 100 * (r.height / r.reference - 1), r.angle, ref.height * 1e3,
        r.flatTop * 1e3, r.edge * 1e3, r.referenceEdge * 1e3, 100 * r.windowVolume,
        100 * r.volumeDrift, 100 * r.particleLoss, r.wallSeconds);
    return r;
}

// 45° at l_c/dx = 8 (H = 6.1 voxels), μ 0.02 Pa s, 100 ms, the mean over 60–100 ms: the
// receding line stalls a little short of rest, so the edge reads a degree or two under
// 45° (docs/method-notes.md, "A puddle under gravity"; other angles, resolutions and the
// advancing puddle: `scripts/verify.py --full puddle`). Asserted: the angle within 3°.
TEST(Puddle, FortyFiveDegreeRidgeHoldsItsAngleUnderItsWeight) {
    const PuddleRun r = relaxPuddle(45, 8, 0.1, 0.04, 0.02);
    EXPECT_NEAR(r.angle, 45.0, 3.0);
    EXPECT_LT(r.particleLoss, 0.01);
    EXPECT_LT(r.volumeDrift, 0.05);
}

}  // namespace
}  // namespace capillary
