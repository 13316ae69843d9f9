// After the pressure projection the discrete divergence on fluid cells is at the
// solver's tolerance.
//
// Reference: equation (1) of pressure_projection.h is the divergence constraint scaled
// by ρ dx/dt, so with relative residual rtol the per-cell divergence left over is
// bounded by rtol × (the divergence before projection) up to the conditioning of the
// AMG-preconditioned norm. The test projects a splash (a ball thrown into a pool, past a
// sphere collider, so solid fractions and free surface both enter) at rtol 1e-10 and
// requires max |∇·u| ≤ 1e-6 × max |∇·u*|.
#include "physics_util.h"

#include "capillary/solvers/pressure_projection.h"

#include <gtest/gtest.h>

using namespace capillary;

TEST(PressureProjection, DivergenceAtSolverTolerance) {
    const char* scene = R"(
domain: {min: [0, 0, 0], max: [0.03, 0.03, 0.03], dx: 0.001}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.03, 0.01, 0.03]}
    - sphere: {center: [0.012, 0.02, 0.015], radius: 0.005, velocity: [0.3, -1.0, 0.1]}
colliders:
  - sphere: {center: [0.022, 0.008, 0.015], radius: 0.004}
solver: {pressure_rtol: 1.0e-10}
)";
    Simulation sim(test::sceneFrom(scene));
    for (int i = 0; i < 5; ++i) sim.substep(sim.nextTimeStep(1.0));

    PressureInputs in = sim.pressureInputs(sim.lastDt());
    in.solve.rtol = 1e-10;
    // Project again a field that is not divergence-free: the grid velocity plus a
    // compressive perturbation, and compare the divergence before and after.
    MacVelocity u = sim.velocity().deepCopy();
    for (auto it = u.comp[0]->beginValueOn(); it; ++it)
        it.setValue(it.getValue() + float(5.0 * sim.geometry().faceCenter(it.getCoord(), 0)[0]));
    const double before = maxFluidDivergence(in, u);
    const PressureResult r = projectPressure(in, u);
    const double after = maxFluidDivergence(in, u);
    std::printf("rows %ld, iterations %d, max divergence %.3e -> %.3e 1/s\n", long(r.rows),
                r.solve.iterations, before, after);
    ASSERT_GT(before, 1.0);
    EXPECT_LT(after, 1e-6 * before);
}
