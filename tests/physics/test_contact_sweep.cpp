// Stability at the extremes (issue 6): "a 10 m/s collider sweep with θ = 45° runs 2000
// substeps without blow-up (kinetic energy bounded, volume within 3%)". (θ = 0° and 90°
// are test_sessile_drop.cpp's FullWettingFilm and NeutralWall.)
//
// A wiper: half a sessile drop of water (the 45° cap of a hemisphere R0 = 1 mm: base
// radius 1.45 mm, 0.60 mm tall; σ = 0.072, no gravity, inviscid) at rest on a static box
// plate y ≤ 0 with contact_angle 45, and a blade — a box mesh collider 2 voxels thick,
// 2.4 mm wide (1.2 mm each side of the z = 0 free-slip symmetry plane; the domain is
// 2.4 mm deep, so liquid beyond the blade's edge flows round it), 1.8 mm tall and
// standing in the plate, also with contact_angle 45 — driven back and forth along x
// through the drop at U = 10 m/s by rigid keyframes, a 4.6 mm stroke each way (its faces
// stop 1 mm from the domain's end walls), for all 2000 substeps (~106 passes, 49 ms).
// R0/dx = 4 (0.25 mm); the time step is the CFL's with the blade's speed (the blade moves
// ≤ cfl = 1 voxel a substep). The first pass strikes the drop (KE at its end 29% of
// ½ m U²; at R0/dx = 4 no particle is left behind the blade in its shadow); the liquid is
// thrown ahead, splashes to the ends and round the edge, and later passes strike what is
// left in the stroke.
#include "box_mesh.h"
#include "drop_util.h"
#include "spherical_cap.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace capillary {
namespace {

constexpr double kR0 = 1e-3;  // m, the hemisphere whose volume the cap has

struct Sweep {
    double keMax = 0, keBound = 0, speedMax = 0, loss = 0;
    size_t inside = 0, shadowMax = 0;
    bool finite = true;
};

// The wiper at the scene defaults (max_particles_per_cell 16), on the lattice dx × dxScale.
Sweep sweep(double dxScale) {
    const auto wall0 = std::chrono::steady_clock::now();
    const double U = 10, theta = 45, dx = dxScale * kR0 / 4;
    const double stroke = 0.0046, x0 = -0.0023;  // the blade's centre runs x0 … x0 + stroke
    const double halfVolume = M_PI * kR0 * kR0 * kR0 / 3;  // the half hemisphere, m³
    const double Rc = test::capSphereRadius(2 * halfVolume, theta * M_PI / 180);
    const std::string blade = test::writeBoxMeshFile("sweep-blade.off", {x0 - dx, -0.0003, -0.001},
                                                     {x0 + dx, 0.0018, 0.0012});
    // Keyframes: there and back at U for 55 ms, past the 2000 substeps (≤ 2000·dx/U = 50 ms).
    std::string keys;
    const double pass = stroke / U;
    for (int i = 0; i <= 120; ++i)
        keys += fmt::format("        - {{time: {:.7f}, translation: [{:.7f}, 0, 0]}}\n", i * pass,
                            (i % 2) * stroke);
    const std::string yaml =
        fmt::format(R"(
domain: {{min: [-0.0035, {0}, 0], max: [0.0035, 0.0024, 0.0024], dx: {1}, walls: free_slip}}
time: {{end: 1.0, fps: 1000}}
gravity: [0, 0, 0]
fluid:
  surface_tension: 0.072
  bodies:
    - sphere: {{center: [0, {2}, 0], radius: {3}}}
colliders:
  - box: {{min: [-0.006, -0.001, -0.001], max: [0.006, 0.0, 0.0034], contact_angle: {4}}}
  - mesh:
      file: {5}
      contact_angle: {4}
      keyframes:
{6})",
                    -3 * dx, dx, -Rc * std::cos(theta * M_PI / 180), Rc, theta, blade, keys);
    Simulation sim(test::sceneFrom(yaml));
    const double n0 = double(sim.particles().size());
    const double v0 = sim.fluidVolume();
    const double mass = sim.scene().fluid.density * halfVolume;
    Sweep r;
    // Energy bound: the blade moves at U; liquid it strikes takes at most its normal
    // velocity, and a head-on hit on liquid moving at −U changes it by 2U, so ½ m (2U)²
    // bounds what the blade can put into the whole drop at once; the surface energy the
    // liquid can release is at most σ times its free surface (< 2πR0²) plus every solid
    // face it can wet (plate, blade, domain walls: < 2·10⁻⁴ m²). 2.1e-4 + 1.4e-5 J.
    r.keBound = 0.5 * mass * (2 * U) * (2 * U) + 0.072 * (2 * M_PI * kR0 * kR0 + 2e-4);
    double readingDrift = 0, minDt = 1;
    size_t keAt = 0, speedAt = 0, relocated = 0;
    double kePass = 0;  // KE at the end of the first pass
    StageTimes stages;
    int n = 0;
    // 2000 substeps at the scene's dt control, frames not shortening them (as
    // test::runSubsteps, which asks with an infinite horizon; a keyframed mesh needs a
    // finite one for its top speed, and 1 s spans every keyframe).
    for (int i = 0; i < 2000; ++i) {
        const SubstepStats s = sim.substep(sim.nextTimeStep(1.0));
        ++n;
        EXPECT_TRUE(std::isfinite(s.kineticEnergy) && std::isfinite(s.maxSpeed)) << "substep " << n;
        if (!std::isfinite(s.kineticEnergy) || !std::isfinite(s.maxSpeed)) {
            r.finite = false;
            break;
        }
        if (s.kineticEnergy > r.keMax) r.keMax = s.kineticEnergy, keAt = size_t(n);
        if (s.maxSpeed > r.speedMax) r.speedMax = s.maxSpeed, speedAt = size_t(n);
        r.loss = std::max(r.loss, std::abs(1 - double(s.particles) / n0));
        readingDrift = std::max(readingDrift, std::abs(s.volume - v0) / v0);
        minDt = std::min(minDt, s.dt);
        relocated += s.reseedRelocated;
        for (size_t k = 0; k < stages.seconds.size(); ++k)
            stages.seconds[k] += s.seconds.seconds[k];
        for (const auto& x : sim.particles().position)
            r.inside += sim.solids().phi(openvdb::Vec3d(x)) < 0;
        if (sim.time() <= pass) {  // the first pass: liquid in the blade's shadow behind it
            const double xb = x0 + U * sim.time();
            size_t behind = 0;
            for (const auto& x : sim.particles().position)
                behind += x[0] < xb - 2 * dx && x[2] < 0.0012 - dx && x[1] < 0.0018;
            r.shadowMax = std::max(r.shadowMax, behind);
            kePass = s.kineticEnergy;
        }
        if (n % 500 == 0) {
            std::printf(
                "  substep %d, t %.2f ms: KE %.3g J, max speed %.3g m/s, %zu particles, %.0f s\n",
                n, sim.time() * 1e3, s.kineticEnergy, s.maxSpeed, s.particles,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
            std::fflush(stdout);
        }
    }
    for (const auto& x : sim.particles().position)
        r.finite &= std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::printf(
        "blade at %.0f m/s through a theta %.0f deg half drop (R0/dx %.2f, max %d particles per "
        "cell), "
        "%d substeps = %.1f ms (%.1f passes, smallest dt %.3g s): max KE %.3g J at substep %zu "
        "(bound %.3g J; 1/2 m U^2 = %.3g J), max speed %.3g m/s = %.2f U at substep %zu, particles "
        "lost %.2f%% of %.0f (reseeding moved %zu from crowded cells), level-set volume reading "
        "drift up to %.0f%%, "
        "%zu particle-substeps inside a solid; first pass: KE at its end %.3g J, at most %zu "
        "particles behind the blade in its shadow; %.0f s wall (contact_angle stage %.0f s)\n",
        U, theta, kR0 / dx, sim.scene().solver.maxParticlesPerCell, n, sim.time() * 1e3,
        sim.time() / pass, minDt, r.keMax, keAt, r.keBound, 0.5 * mass * U * U, r.speedMax,
        r.speedMax / U, speedAt, 100 * r.loss, n0, relocated, 100 * readingDrift, r.inside, kePass,
        r.shadowMax, wall, stages[Stage::ContactAngle]);
    return r;
}

// Speed bound: the liquid is pushed at U; a splash sheet's tip leaves a blade faster than
// it, and liquid hit head-on changes by 2U: 3U is the "no blow-up" line — an instability
// runs past it within a few substeps.
constexpr double kSpeedBound = 30;

// At the default cap, three lattices (R0/dx = 4 and dx × 0.97, × 1.03), as where the cells
// crowd depends on the lattice. Reseeding deletes nothing (it moves a crowded cell's
// excess to its neighbours, particles/seeding.h), so "volume within 3%" says that no
// particle is lost at all (out of the domain or inside a solid); the level-set volume
// reading is no measure of a splash (+700% measured: spray under 2 voxels reads one
// voxel-radius sphere per particle).
// Measured (2026-12-24, R0/dx = 4 / × 0.97 / × 1.03, 2000 substeps ≈ 50 ms, ~108 passes):
// particles lost 0 of 248 / 272 / 213 (reseeding moved 24 / 14 / 3 out of crowded cells),
// KE max 2.35e-5 / 2.22e-5 / 2.32e-5 J at substep 13–14 (the first strike; bound
// 2.24e-4 J), max speed 17.5 / 16.3 / 22.3 m/s (≤ 2.23 U), particle-substeps inside a
// solid 0 / 0 / 1 (of ~4.5e5; the last one also when reseeding deleted, so it is the
// push-out's, not the move's; bounded at 2), at most 0 / 15 / 0 particles in the blade's
// shadow during the first pass, 197 / 207 / 198 s wall on the 2-core machine (two tests
// at once), half of it the contact-angle stage.
// Before, when reseeding deleted a crowded cell's excess: 4.84%, 14.3%, 0.00% lost
// (2026-12-24, the domain walls exact mirrors; 0.81%, 36.8%, 0.00% the day before, with
// the walls' drag), which is why this test set max_particles_per_cell 64 then.
void expectBoundedAndWhole(double dxScale) {
    const Sweep r = sweep(dxScale);
    EXPECT_TRUE(r.finite);
    EXPECT_LT(r.keMax, r.keBound);
    EXPECT_LT(r.speedMax, kSpeedBound);
    EXPECT_LT(r.loss, 0.03);
    EXPECT_LE(r.inside, 2u);
}

TEST(ContactSweep, BladeAtTenMetresPerSecondThroughWettingDropStaysBoundedAndWhole) {
    expectBoundedAndWhole(1.0);
}
TEST(ContactSweep, OnALatticeThreePercentFinerTooStaysBoundedAndWhole) {
    expectBoundedAndWhole(0.97);
}
TEST(ContactSweep, OnALatticeThreePercentCoarserTooStaysBoundedAndWhole) {
    expectBoundedAndWhole(1.03);
}

}  // namespace
}  // namespace capillary
