// The variational viscosity step (solvers/viscosity_solve.h) against flows with known
// answers.
//
// Plane Poiseuille flow: a slab of liquid (μ = 1 Pa·s) between two collider plates a gap
// H = 1 mm apart falls under gravity; within a few viscous times τ = ρH²/(π²μ) ≈ 0.1 ms
// its middle reaches the steady profile v(x) = ρg (x − x0)(x1 − x)/(2μ) (peak 1.23 mm/s).
// The plates' surfaces sit a quarter voxel off the face lattice, so the no-slip ghost
// values (not the face positions) must put the walls where they are; the domain walls
// are free-slip symmetry planes, so the slab is infinite in z. There are no periodic
// boundaries, so the slab has ends: its free top and bottom. The viscous step is not
// divergence-free there and the projection after it corrects the whole column,
// uniformly, by an amount that falls as 1/length (measured at 16 cells across: core
// 2.4%, 1.3%, 0.7% fast for slabs 6, 12, 24 H long); the slab here is 24 H long and the
// profile is read at its mid-height. Asserted: max |v − v_exact| / v_max within 2% at 16
// and 32 cells across the gap and 3% at 8 (the solve alone converges at second order,
// the 32-cell figure is held by the ends). The same with the plates a fiftieth and a
// two-hundred-fiftieth of a voxel past the cell centres, where the no-slip ghost clamps.
//
// Rigid rotation: ε = 0 for a rigid motion and the stress is symmetric, so a spinning
// ball of very viscous liquid (μ = 1 Pa·s, ω = 20 rad/s, R = 6 mm) in free flight keeps
// its angular momentum: within 1% over 100 substeps (20 ms), and within 0.5% of the same
// ball without viscosity (what APIC alone keeps). A viscous step that damped rotation
// (a drag, or a Laplacian form without the free-surface traction) would spin the ball
// down on the viscous time ρR²/μ ≈ 36 ms, i.e. by tens of per cent here.
//
// Dissipation of a uniform strain: in a free sphere the potential flow u = A(−x, 2y, −z)
// (the l = 2 drop's flow) has ε = A diag(−1, 2, −1) and loses kinetic energy at
// 2μ∫ε:ε dV = 12 μ A² V, its kinetic energy being ½ρ∫|u|² dV = 0.6 ρ A² R² V: the energy
// falls at 20μ/(ρR²), whatever the free surface does (to first order in dt). One viscous
// solve of the field imposed on a drop of R/dx = 8, 12, 16 (water-like, μ = 0.068 Pa·s,
// dt = 10 µs, ν dt/dx² ≈ 0.01–0.03) must lose its face-weighted kinetic energy
// Σ ½ρ V_f u² at that rate within 5% (measured −1.0%, −1.9%, −2.1%), and so must the
// velocity after the pressure projection that follows it (+0.3%, −0.8%, −1.5%); 2 s. ∇²u = 0 for this field, so a
// Laplacian viscosity without the free-surface traction would not damp it at all.
#include "physics_util.h"

#include "capillary/solvers/control_volume_fractions.h"
#include "capillary/solvers/pressure_projection.h"
#include "capillary/solvers/viscosity_solve.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace capillary;

namespace {

constexpr double kRho = 1000, kMu = 1.0, kG = 9.81, kGap = 1e-3, kSlab = 24 * kGap;

// max |v − v_exact| / v_max over the gap at the slab's mid-height; the plates' surfaces
// at x0 = plateVoxels·dx and x1 = x0 + H.
double poiseuilleError(int cellsAcross, double plateVoxels = 1.25) {
    const double dx = kGap / cellsAcross;
    const double x0 = plateVoxels * dx, x1 = x0 + kGap;  // plate surfaces, off the face lattice
    const double width = kGap + 3 * dx;                  // 3 cells of plate in all
    const std::string yaml =
        fmt::format(R"(
domain: {{min: [0, 0, 0], max: [{w}, {ymax}, {zmax}], dx: {dx}, walls: free_slip}}
time: {{fps: 1000}}
gravity: [0, -{g}, 0]
fluid:
  density: {rho}
  viscosity: {mu}
  bodies:
    - box: {{min: [0, {y0}, 0], max: [{w}, {y1}, {zmax}]}}
colliders:
  - box: {{min: [-1, -1, -1], max: [{x0}, 1, 1]}}
  - box: {{min: [{x1}, -1, -1], max: [1, 1, 1]}}
solver: {{viscosity_rtol: 1.0e-10, density_correction: 0}}
)",
                    fmt::arg("w", width), fmt::arg("ymax", kSlab + 4 * kGap),
                    fmt::arg("zmax", 4 * dx), fmt::arg("dx", dx), fmt::arg("g", kG),
                    fmt::arg("rho", kRho), fmt::arg("mu", kMu), fmt::arg("y0", 2 * kGap),
                    fmt::arg("y1", kSlab + 2 * kGap), fmt::arg("x0", x0), fmt::arg("x1", x1));
    // (density_correction 0: its target divergence would stir this slow flow, 1 mm/s.)
    Simulation sim(test::sceneFrom(yaml));
    test::runUntil(sim, 2e-3);  // 20 viscous times; the slab falls ~2 µm

    const GridGeometry& g = sim.geometry();
    const double exactPeak = kRho * kG * kGap * kGap / (8 * kMu);
    auto v = sim.velocity().comp[1]->getConstAccessor();
    const int j = int(std::lround((2 * kGap + kSlab / 2) / dx));
    double error = 0, peak = 0;
    for (int i = 0; i < g.cells()[0]; ++i) {
        const double x = (i + 0.5) * dx;
        if (x <= x0 || x >= x1) continue;
        double down = 0;
        for (int k = 0; k < g.cells()[2]; ++k) down -= v.getValue({i, j, k});
        down /= g.cells()[2];
        const double exact = kRho * kG * (x - x0) * (x1 - x) / (2 * kMu);
        error = std::max(error, std::abs(down - exact) / exactPeak);
        peak = std::max(peak, down);
    }
    std::printf(
        "Poiseuille, %d cells across: peak %.4f mm/s (exact %.4f), max error %.2f%% "
        "of the peak\n",
        cellsAcross, 1e3 * peak, 1e3 * exactPeak, 100 * error);
    return error;
}

// L_z per particle, and ω_z = L_z / I_z, of the particles about their centroid.
struct Spin {
    double L, omega;
};
Spin spinZ(const Particles& p) {
    const openvdb::Vec3d c = test::particleCentroid(p);
    double L = 0, I = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const openvdb::Vec3d r = openvdb::Vec3d(p.position[i]) - c;
        const openvdb::Vec3d v(p.velocity[i]);
        L += r[0] * v[1] - r[1] * v[0];
        I += r[0] * r[0] + r[1] * r[1];
    }
    return {L / double(p.size()), L / I};
}

// Σ ½ ρ V_f u² over the faces of u (J).
double faceKineticEnergy(const Simulation& sim, const MacVelocity& u,
                         const ControlVolumeFractions& V) {
    double ke = 0;
    for (int a = 0; a < 3; ++a) {
        auto vf = V.face[a]->getConstAccessor();
        for (auto it = u.comp[a]->cbeginValueOn(); it; ++it)
            ke += 0.5 * sim.scene().fluid.density * vf.getValue(it.getCoord()) * double(*it) *
                  double(*it);
    }
    const double dx = sim.geometry().dx();
    return ke * dx * dx * dx;
}

// The energy decay rate of the imposed strain over one viscous solve, and after the
// projection too, as a fraction of 20μ/(ρR²).
std::pair<double, double> strainDissipation(int cellsPerRadius) {
    const double R = 0.002, mu = 0.068, dt = 1e-5, A = 1.0, dx = R / cellsPerRadius;
    Simulation sim(test::sceneFrom(fmt::format(R"(
domain: {{min: [-{L}, -{L}, -{L}], max: [{L}, {L}, {L}], dx: {dx}}}
gravity: [0, 0, 0]
fluid:
  viscosity: {mu}
  bodies:
    - sphere: {{center: [0, 0, 0], radius: {R}}}
)",
                                               fmt::arg("L", 1.5 * R), fmt::arg("dx", dx),
                                               fmt::arg("mu", mu), fmt::arg("R", R))));
    sim.substep({/*dt=*/dt, StepLimit::Cfl});  // builds φf, the band and the solids
    const GridGeometry& g = sim.geometry();
    MacVelocity u = sim.velocity().deepCopy();
    for (int a = 0; a < 3; ++a)
        for (auto it = u.comp[a]->beginValueOn(); it; ++it) {
            openvdb::Vec3d x = g.cellCenter(it.getCoord());
            x[a] -= 0.5 * dx;  // the face of component a
            it.setValue(float(A * (a == 1 ? 2 : -1) * x[a]));
        }
    ViscosityInputs in = sim.viscosityInputs(dt);
    in.solve.rtol = 1e-10;
    const ControlVolumeFractions V =
        ControlVolumeFractions::compute(g, *in.phi, *in.solids, *in.band);
    const double ke0 = faceKineticEnergy(sim, u, V);
    MacVelocity viscous = u.deepCopy();
    solveViscosity(in, viscous);
    MacVelocity projected = viscous.deepCopy();
    PressureInputs p = sim.pressureInputs(dt);
    p.solve.rtol = 1e-10;
    projectPressure(p, projected);
    const double lamb = 20 * mu / (sim.scene().fluid.density * R * R);
    const double viscousRate = (ke0 - faceKineticEnergy(sim, viscous, V)) / (ke0 * dt) / lamb;
    const double projectedRate = (ke0 - faceKineticEnergy(sim, projected, V)) / (ke0 * dt) / lamb;
    std::printf(
        "uniform strain in a sphere, R/dx = %d: kinetic energy decay rate %+.2f%% of "
        "20 mu/(rho R^2) after the viscous solve, %+.2f%% after the projection\n",
        cellsPerRadius, 100 * (viscousRate - 1), 100 * (projectedRate - 1));
    return {viscousRate, projectedRate};
}

}  // namespace

TEST(Viscosity, UniformStrainDissipatesTwoMuEpsilonSquared) {
    for (int n : {8, 12, 16}) {
        const auto [viscous, projected] = strainDissipation(n);
        EXPECT_NEAR(viscous, 1.0, 0.05) << "R/dx = " << n;
        EXPECT_NEAR(projected, 1.0, 0.05) << "R/dx = " << n;
    }
}

TEST(Viscosity, PlanePoiseuilleProfile) {
    EXPECT_LT(poiseuilleError(8), 0.03);
    EXPECT_LT(poiseuilleError(16), 0.02);
    EXPECT_LT(poiseuilleError(32), 0.02);
}

// The plates a fiftieth of a voxel past the cell-centre lattice (x0 = 1.52 dx): the
// v-faces beside them lie 0.02 dx inside the liquid, θ = 0.02, where the no-slip ghost is
// clamped; the wall sample's volume is raised with it (solvers/viscosity_solve.h), or
// those faces would keep a fiftieth of their drag and the profile would run fast.
TEST(Viscosity, PlanePoiseuilleWithPlatesJustPastTheCellCentres) {
    EXPECT_LT(poiseuilleError(16, 1.52), 0.02);
    EXPECT_LT(poiseuilleError(16, 1.504), 0.02);
}

TEST(Viscosity, RigidRotationIsNotDamped) {
    const char* kBall = R"(
domain: {min: [0, 0, 0], max: [0.024, 0.024, 0.024], dx: 0.001}
gravity: [0, 0, 0]
fluid:
  viscosity: 1.0
  bodies:
    - sphere: {center: [0.012, 0.012, 0.012], radius: 0.006, angular_velocity: [0, 0, 20]}
)";
    // ω = L/I also falls as the ball flattens under its spin (I grows; measured 5% with
    // μ = 0, 1.7% at μ = 1 Pa·s, which resists the flattening), so L is what is asserted.
    auto run = [&](double mu) {
        Simulation sim(test::sceneFrom(kBall, {fmt::format("fluid.viscosity={}", mu)}));
        const Spin s0 = spinZ(sim.particles());
        int iterations = 0;
        for (int i = 0; i < 100; ++i)
            iterations = sim.substep({/*dt=*/2e-4, StepLimit::Cfl}).viscosityIterations;
        const Spin s1 = spinZ(sim.particles());
        std::printf(
            "spinning ball, mu = %g Pa s, 100 substeps: L per particle %.4f%%, omega "
            "%.3f%% (%d viscosity iterations in the last)\n",
            mu, 100 * (s1.L / s0.L - 1), 100 * (s1.omega / s0.omega - 1), iterations);
        return s1.L / s0.L;
    };
    const double inviscid = run(0), viscous = run(1.0);
    EXPECT_NEAR(viscous, 1.0, 0.01);
    EXPECT_NEAR(viscous, inviscid, 0.005);  // viscosity adds no measurable loss
}
