// Sessile drops (issue 6): a hemisphere of water on a plate with contact angle θ, no
// gravity, relaxes to the spherical cap of its volume at θ. One quarter is simulated:
// the domain walls x = 0 and z = 0 are free-slip symmetry planes through the drop's axis.
#include "physics_util.h"
#include "spherical_cap.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace capillary {
namespace {

constexpr double kR0 = 1e-3;  // m, the hemisphere's radius

// The quarter drop at R0/dx = cellsPerRadius, the plate y ≤ 0 a box collider.
std::string sessileScene(double theta, double cellsPerRadius) {
    const double dx = kR0 / cellsPerRadius;
    return fmt::format(R"(
domain: {{min: [0, {0}, 0], max: [0.0026, 0.0019, 0.0026], dx: {1}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  surface_tension: 0.072
  bodies:
    - sphere: {{center: [0, 0, 0], radius: {2}}}
colliders:
  - box: {{min: [-0.003, -0.001, -0.003], max: [0.003, 0.0, 0.003], contact_angle: {3}}}
)",
                       -3 * dx, dx, kR0, theta);
}

struct CapHistory { double meanAngle = 0, meanBase = 0, lastAngle = 0; int samples = 0; };

// Runs to `end` and averages the fitted cap over the last `window` seconds (the drop
// rocks about its equilibrium: inviscid, the contact line free).
CapHistory relax(double theta, double cellsPerRadius, double end, double window, bool print) {
    std::vector<std::string> overrides;
    if (const char* e = std::getenv("CAP_SET")) {
        std::string all = e;
        for (size_t a = 0, b; a < all.size(); a = b + 1) {
            b = all.find(',', a);
            if (b == std::string::npos) b = all.size();
            overrides.push_back(all.substr(a, b - a));
        }
    }
    Simulation sim(test::sceneFrom(sessileScene(theta, cellsPerRadius), overrides));
    const double dx = sim.geometry().dx();
    CapHistory h;
    double nextPrint = 0;
    test::runUntil(sim, end, [&](const SubstepStats& s) {
        if (s.time < end - window && !(print && s.time >= nextPrint)) return;
        const test::SphericalCap cap = test::fitSphericalCap(sim.fluidSdf(), sim.geometry(), 0.0, 2 * dx);
        if (print && s.time >= nextPrint) {
            std::printf("t %.4f  angle %.2f deg  base %.3f mm  R %.3f mm  KE %.3g  vol %.4g\n", s.time,
                        cap.angle() * 180 / M_PI, cap.baseRadius() * 1e3, cap.radius * 1e3,
                        s.kineticEnergy, s.volume);
            nextPrint += 0.001;
        }
        if (s.time >= end - window) {
            h.meanAngle += cap.angle();
            h.meanBase += cap.baseRadius();
            ++h.samples;
            h.lastAngle = cap.angle();
        }
    });
    h.meanAngle /= h.samples;
    h.meanBase /= h.samples;
    return h;
}

TEST(SessileDropDebug, Relaxes) {
    for (double theta : {std::atof(std::getenv("THETA") ? std::getenv("THETA") : "60")}) {
        const double end = std::atof(std::getenv("TEND") ? std::getenv("TEND") : "0.02");
        const double window = std::atof(std::getenv("WINDOW") ? std::getenv("WINDOW") : "0.005");
        const double cells = std::atof(std::getenv("CELLS") ? std::getenv("CELLS") : "10");
        const CapHistory h = relax(theta, cells, end, window, std::getenv("PRINT") != nullptr);
        std::printf("theta %.0f: mean angle %.2f, base %.3f mm (cap %.3f mm)\n", theta,
                    h.meanAngle * 180 / M_PI, h.meanBase * 1e3,
                    test::capBaseRadius(2.0 / 3 * M_PI * kR0 * kR0 * kR0, theta * M_PI / 180) * 1e3);
    }
}

}  // namespace
}  // namespace capillary
