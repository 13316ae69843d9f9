// capillary/solvers/linear_solve.h — one KSP solve with a named option prefix.
//
//   SolveResult r = solveSpd(A, b, x, {"pressure_", /*rtol=*/1e-8});
//   // r.iterations, r.residual, r.setupSeconds, r.solveSeconds
//
// Defaults (each overridable from the command line with the prefix, e.g.
// -pressure_ksp_type, -pressure_pc_type gamg, -pressure_ksp_rtol 1e-10):
//   KSP CG on the unpreconditioned residual norm, PC SolveOptions::defaultPc — hypre
//   BoomerAMG for pressure, with HMIS coarsening, ext+i interpolation, P_max 4, strong
//   threshold 0.5 and one level of aggressive coarsening (these whenever the PC is hypre)
//   — measured on this project's 7-point systems in docs/performance.md; Jacobi or
//   BoomerAMG for viscosity, by the system's stiffness (viscosity_solve.h).
// The converged reason is always read: a diverged or stalled solve throws
// capillary::Error naming the system, the reason, the iterations and the residual.
#pragma once

#include <petscksp.h>

#include <string>

namespace capillary {

struct SolveOptions {
    std::string prefix;  // "pressure_" or "viscosity_"
    double rtol = 1e-8;
    double atol = 0;  // absolute residual floor (units of the right-hand side)
    int maxIterations = 1000;
    std::string defaultPc = "hypre";  // -<prefix>pc_type unless the user gave one
};

struct SolveResult {
    bool success = false;
    int iterations = 0;
    double residual = 0;  // final (preconditioned or unpreconditioned, per KSP norm)
    double rhsNorm = 0;
    double setupSeconds = 0;
    double solveSeconds = 0;
    std::string reason;
};

SolveResult solveSpd(Mat A, Vec b, Vec x, const SolveOptions& options);

}  // namespace capillary
