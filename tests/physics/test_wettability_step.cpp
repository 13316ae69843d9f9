// A drop on a wettability step (issue 6: a contact angle that varies over a collider,
// geometry/wetting.h). A 1 mm hemisphere sits across x = 0 on a plate whose contact
// angle is 90° for x > 0 and, by a contact_angle_regions box, 30° for x < 0. On the
// neutral half the hemisphere is already at equilibrium; on the wetting half Young's
// unbalanced force σ(cos 30° − cos 90°) per unit length of contact line pulls the line
// out, so the liquid flows onto the wetting side: its centre of mass moves towards −x.
// Order of magnitude: the force on the drop's half-perimeter, projected on x, is about
// σ cos 30° · 2R0 = 1.2e-4 N on m = ρ(2/3)πR0³ = 2.1e-6 kg — ~60 m/s², 0.75 mm in 5 ms
// if nothing resisted, and the capillary time √(ρR0³/σ) is 3.7 ms: within 10 ms the drop
// can leave the neutral side. At equilibrium it is the 30° cap (base radius 1.69 mm)
// wholly on the wetting side, its centre of mass at least a base radius left of the
// step — so moving it by more than half of R0 in 10 ms is the flow the physics asks for,
// and no flow (a region ignored: the control's 90° everywhere) moves it by ~0.
// Measured at R0/dx = 6: −2.22 mm (the drop reaches the domain wall x = −2.6 mm, a
// symmetry plane), control +0.009 mm.
// Control: the same plate with 90° everywhere must not move the centre (symmetry).
// Half the drop is simulated: the domain wall z = 0 is a free-slip symmetry plane.
#include "physics_util.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace capillary {
namespace {

constexpr double kR0 = 1e-3;  // m

std::string stepScene(bool withStep, double cellsPerRadius) {
    const double dx = kR0 / cellsPerRadius;
    return fmt::format(
        R"(
domain: {{min: [-0.0026, {0}, 0], max: [0.0026, 0.0019, 0.0026], dx: {1}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  surface_tension: 0.072
  bodies:
    - sphere: {{center: [0, 0, 0], radius: {2}}}
colliders:
  - box: {{min: [-0.003, -0.001, -0.003], max: [0.003, 0.0, 0.003], contact_angle: 90{3}}}
)",
        -3 * dx, dx, kR0,
        withStep ? ",\n          contact_angle_regions: [{box: {min: [-0.004, -0.002, -0.004], "
                   "max: [0, 0.001, 0.004], contact_angle: 30}}]"
                 : "");
}

// The particles' centre of mass along x (equal-mass particles).
double centreOfMassX(const Simulation& sim) {
    double sum = 0;
    for (const auto& p : sim.particles().position) sum += p[0];
    return sim.particles().size() ? sum / double(sim.particles().size()) : std::nan("");
}

double displacementAfter(bool withStep, double end) {
    Simulation sim(test::sceneFrom(stepScene(withStep, 6)));
    const double x0 = centreOfMassX(sim);
    test::runUntil(sim, end,
                   [](const SubstepStats& s) { ASSERT_TRUE(std::isfinite(s.kineticEnergy)); });
    const double d = centreOfMassX(sim) - x0;
    std::printf("%s: centre of mass moved %.4f mm along x in %.0f ms (R0/dx = 6)\n",
                withStep ? "30 deg | 90 deg step" : "90 deg everywhere", d * 1e3, end * 1e3);
    return d;
}

TEST(WettabilityStep, DropFlowsOntoTheWettingSide) {
    const double end = 0.01;
    const double moved = displacementAfter(true, end);
    const double control = displacementAfter(false, end);
    EXPECT_LT(moved, -0.5 * kR0);              // towards the 30° side, at least 0.5 mm
    EXPECT_LT(std::abs(control), 0.02 * kR0);  // the uniform plate: no drift
}

}  // namespace
}  // namespace capillary
