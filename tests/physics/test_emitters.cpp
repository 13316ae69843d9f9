// Fluid emitters (particles/emitters.h): the volume they add, where, and when.
//
// Reference: an emitter of rate Q open over [start, end] adds Q·(end − start) of liquid.
// - Zero gravity, no bodies (the run starts with no particles at all): the particles
//   added × particle volume dx³/particles_per_cell equal Q·(end − start) minus less than
//   one particle (the fraction carried between substeps), at every substep
//   |N(t)·Vp − Q·|[0, t] ∩ [start, end]|| < Vp; every particle starts inside the emitter
//   box with its velocity; none are added before start or after end.
// - A sphere emitter cut by a domain wall and a collider places every particle in the
//   free part of the ball and still emits Q·T (within one particle).
// - A pour under gravity onto a box collider standing on the domain's floor: 1.7 s after
//   the pour ends, the fluid volume on the level set (Simulation::fluidVolume) is Q·T
//   within 20%, the particles × Vp are Q·T within one particle (none is deleted), and no
//   particle is ever inside the collider (φs > 0). Measured +17.4% (2026-12-24; +16.0%
//   when reseeding deleted the excess of crowded cells, 7.1% of the particles), still
//   falling (+29% at 1 s, +18% at 1.5 s, measured before). Of that, +8.6% is what the
//   level set reads for this pool at this resolution anyway: the same pool seeded as a
//   body at rest reads +8.6% (φf reaches into the block collider's faces). The rest: the
//   emitted particles are not inset from the free surface as seeded bodies are (the
//   surface lies (r − s/2)·dx above the top particles), and the falling jet stretches its
//   particles apart (5-6 per cell in the fresh pool against 8), which the density
//   correction only slowly undoes.
#include "physics_util.h"

#include "capillary/geometry/analytic_shape.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

using namespace capillary;

namespace {
double overlap(double t0, double t1, double a, double b) {
    return std::max(0.0, std::min(t1, b) - std::max(t0, a));
}
}  // namespace

TEST(Emitter, BoxInZeroGravityEmitsRateTimesTimeInsideTheBox) {
    // 10 x 10 x 5 cells of 2 mm; the emitter a 4 x 4 x 4 mm box near the top.
    const double Q = 2e-6, start = 0.01, end = 0.2637;  // Q (end - start) = 507.4 particles
    const Scene scene = test::sceneFrom(fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.02, 0.02, 0.01], dx: 0.002}}
time: {{end: 0.5, fps: 24}}
gravity: [0, 0, 0]
fluid:
  emitters:
    - box: {{min: [0.008, 0.012, 0.003], max: [0.012, 0.016, 0.007], velocity: [0, -0.05, 0],
            start: {}, end: {}, rate: {}}}
)",
                                                    start, end, Q));
    Simulation sim(scene);  // no bodies: the initial projection runs on no particles
    EXPECT_EQ(sim.particles().size(), 0u);
    EXPECT_EQ(sim.fluidVolume(), 0.0);
    const double dx = 0.002, Vp = dx * dx * dx / 8;
    const Shape& box = scene.fluid.emitters[0].shape;
    size_t emitted = 0, reseedAdded = 0, outside = 0, wrongVelocity = 0;
    double worst = 0, t0 = 0;
    int substeps = 0;
    test::runUntil(sim, 0.4, [&](const SubstepStats& s) {
        ++substeps;
        const double t1 = s.time;
        if (overlap(t0, t1, start, end) == 0) EXPECT_EQ(s.emitted, 0u) << "t = " << t1;
        emitted += s.emitted;
        reseedAdded += s.reseedAdded;
        worst = std::max(worst, std::abs(emitted * Vp - Q * overlap(0, t1, start, end)));
        // The emitted particles are the last ones, as emission is the substep's last act.
        const Particles& p = sim.particles();
        ASSERT_GE(p.size(), s.emitted);
        for (size_t i = p.size() - s.emitted; i < p.size(); ++i) {
            const openvdb::Vec3d x(p.position[i]);
            if (signedDistance(box, x) > 1e-6 * dx) ++outside;
            if ((p.velocity[i] - openvdb::Vec3f(0, -0.05f, 0)).length() > 1e-6f ||
                !p.affine[i].eq(openvdb::Mat3s::zero()))
                ++wrongVelocity;
        }
        t0 = t1;
    });
    std::printf(
        "box emitter: %zu particles x Vp = %.6g m^3 vs Q T = %.6g m^3 (%+.3g particles), "
        "worst |N Vp - Q t| over %d substeps %.3g particles\n",
        emitted, emitted * Vp, Q * (end - start), (emitted * Vp - Q * (end - start)) / Vp, substeps,
        worst / Vp);
    EXPECT_LT(std::abs(emitted * Vp - Q * (end - start)), Vp);
    EXPECT_LT(worst, Vp);
    EXPECT_EQ(outside, 0u);
    EXPECT_EQ(wrongVelocity, 0u);
    EXPECT_EQ(sim.particles().size(), emitted + reseedAdded);
}

TEST(Emitter, SphereCutByAWallAndAColliderEmitsOnlyInItsFreePart) {
    // A ball of 5 mm centred on the x = 0 wall, its lower part inside a box collider.
    const double Q = 4e-6, T = 0.1;
    const Scene scene = test::sceneFrom(fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.02, 0.02, 0.02], dx: 0.002}}
time: {{end: 0.1, fps: 24}}
gravity: [0, 0, 0]
fluid:
  emitters:
    - sphere: {{center: [0, 0.01, 0.01], radius: 0.005, end: {}, rate: {}}}
colliders:
  - box: {{min: [-0.01, -0.01, -0.01], max: [0.03, 0.009, 0.03]}}
)",
                                                    T, Q));
    Simulation sim(scene);
    const double dx = 0.002, Vp = dx * dx * dx / 8;
    const Shape& ball = scene.fluid.emitters[0].shape;
    size_t emitted = 0, misplaced = 0;
    test::runUntil(sim, T, [&](const SubstepStats& s) {
        emitted += s.emitted;
        const Particles& p = sim.particles();
        for (size_t i = p.size() - s.emitted; i < p.size(); ++i) {
            const openvdb::Vec3d x(p.position[i]);
            if (signedDistance(ball, x) > 1e-6 * dx || x[0] <= 0 || !(sim.solids().phi(x) > 0))
                ++misplaced;
        }
    });
    std::printf("cut sphere emitter: %zu particles x Vp vs Q T: %+.3g particles\n", emitted,
                (emitted * Vp - Q * T) / Vp);
    EXPECT_LT(std::abs(emitted * Vp - Q * T), Vp);
    EXPECT_EQ(misplaced, 0u);
}

TEST(Emitter, PourUnderGravitySettlesToRateTimesTime) {
    // A 3 x 4 x 1 cm tank (15 x 20 x 5 cells of 2 mm) with a 1 cm wide, 8 mm tall block on
    // its floor; a 14 x 6 mm jet at 0.2 m/s (Q / area = 0.18 m/s) pours onto the block from
    // 1.6 cm above it for 0.3 s, then the pool (about 9 cells deep) settles.
    const double Q = 1.5e-5, T = 0.3, settled = 2.0;
    const Scene scene = test::sceneFrom(fmt::format(R"(
domain: {{min: [0, 0, 0], max: [0.03, 0.04, 0.01], dx: 0.002}}
time: {{end: {}, fps: 24}}
fluid:
  emitters:
    - box: {{min: [0.008, 0.024, 0.002], max: [0.022, 0.03, 0.008], velocity: [0, -0.2, 0],
            end: {}, rate: {}}}
colliders:
  - box: {{min: [0.01, -0.01, -0.01], max: [0.02, 0.008, 0.02]}}
)",
                                                    settled, T, Q));
    Simulation sim(scene);
    const double dx = 0.002, Vp = dx * dx * dx / 8;
    size_t emitted = 0, inside = 0;
    double minPhi = 1;
    test::runUntil(sim, settled, [&](const SubstepStats& s) {
        emitted += s.emitted;
        for (const openvdb::Vec3f& x : sim.particles().position) {
            const double phi = sim.solids().phi(openvdb::Vec3d(x));
            minPhi = std::min(minPhi, phi);
            if (!(phi > 0)) ++inside;
        }
    });
    const double V = sim.fluidVolume(), exact = Q * T;
    std::printf(
        "pour: emitted %zu particles (%+.3g particles from Q T), %zu particles at the "
        "end (x Vp %+.2f%%), settled level-set volume %.4g m^3 vs Q T = %.4g m^3 "
        "(%+.2f%%), max speed %.3g m/s, min phi_s %.3g dx\n",
        emitted, (emitted * Vp - exact) / Vp, sim.particles().size(),
        100 * (sim.particles().size() * Vp / exact - 1), V, exact, 100 * (V / exact - 1),
        sim.maxParticleSpeed(), minPhi / dx);
    EXPECT_LT(std::abs(emitted * Vp - exact), Vp);
    EXPECT_NEAR(V / exact, 1.0, 0.20);
    EXPECT_LT(std::abs(sim.particles().size() * Vp - exact), Vp);
    EXPECT_EQ(inside, 0u);
}
