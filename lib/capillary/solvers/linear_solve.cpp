#include "capillary/solvers/linear_solve.h"

#include "capillary/core/error.h"
#include "capillary/solvers/petsc_session.h"

#include <fmt/format.h>

#include <chrono>

namespace capillary {

namespace {

// Puts `-<prefix><name> value` into PETSc's options database unless the user gave it.
void setDefaultOption(const std::string& prefix, const char* name, const char* value) {
    const std::string key = "-" + prefix + name;
    PetscBool given = PETSC_FALSE;
    CAPILLARY_PETSC(PetscOptionsHasName(nullptr, nullptr, key.c_str(), &given));
    if (!given) CAPILLARY_PETSC(PetscOptionsSetValue(nullptr, key.c_str(), value));
}

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SolveResult solveSpd(Mat A, Vec b, Vec x, const SolveOptions& o) {
    const std::string& p = o.prefix;
    setDefaultOption(p, "ksp_type", "cg");
    // The true (unpreconditioned) residual, so that rtol and the residual in stats.csv
    // mean the same for every preconditioner; free for CG.
    setDefaultOption(p, "ksp_norm_type", "unpreconditioned");
    // The preconditioner: the user's -<prefix>pc_type, else this system's default — set on
    // the PC, not in the options database, where it would look like the user's choice to
    // every later solve with the same prefix.
    char given[64] = "";
    PetscBool userPc = PETSC_FALSE;
    CAPILLARY_PETSC(PetscOptionsGetString(nullptr, nullptr, ("-" + p + "pc_type").c_str(), given,
                                          sizeof given, &userPc));
    const std::string pcType = userPc ? std::string(given) : o.defaultPc;
    if (pcType == "hypre") {
        setDefaultOption(p, "pc_hypre_type", "boomeramg");
        setDefaultOption(p, "pc_hypre_boomeramg_coarsen_type", "HMIS");
        setDefaultOption(p, "pc_hypre_boomeramg_interp_type", "ext+i");
        setDefaultOption(p, "pc_hypre_boomeramg_P_max", "4");
        setDefaultOption(p, "pc_hypre_boomeramg_strong_threshold", "0.5");
        setDefaultOption(p, "pc_hypre_boomeramg_agg_nl", "1");
    }

    KSP ksp;
    CAPILLARY_PETSC(KSPCreate(PetscObjectComm(PetscObject(A)), &ksp));
    CAPILLARY_PETSC(KSPSetOptionsPrefix(ksp, p.c_str()));
    CAPILLARY_PETSC(KSPSetOperators(ksp, A, A));
    CAPILLARY_PETSC(KSPSetTolerances(ksp, o.rtol, o.atol, PETSC_DEFAULT, o.maxIterations));
    PC pc;
    CAPILLARY_PETSC(KSPGetPC(ksp, &pc));
    CAPILLARY_PETSC(PCSetType(pc, pcType.c_str()));
    CAPILLARY_PETSC(KSPSetFromOptions(ksp));

    SolveResult r;
    CAPILLARY_PETSC(VecNorm(b, NORM_2, &r.rhsNorm));
    auto t0 = std::chrono::steady_clock::now();
    CAPILLARY_PETSC(KSPSetUp(ksp));
    r.setupSeconds = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    CAPILLARY_PETSC(KSPSolve(ksp, b, x));
    r.solveSeconds = seconds(t0);

    KSPConvergedReason reason;
    PetscInt its = 0;
    PetscReal rnorm = 0;
    CAPILLARY_PETSC(KSPGetConvergedReason(ksp, &reason));
    CAPILLARY_PETSC(KSPGetIterationNumber(ksp, &its));
    CAPILLARY_PETSC(KSPGetResidualNorm(ksp, &rnorm));
    r.iterations = int(its);
    r.residual = double(rnorm);
    r.reason = KSPConvergedReasons[reason];
    r.success = reason > 0;
    KSPDestroy(&ksp);
    if (!r.success)
        throw Error(p + "solve",
                    fmt::format("the linear solve did not converge: {} after {} iterations, "
                                "residual {:.3e} (right-hand side norm {:.3e}); try "
                                "-{}ksp_monitor_true_residual, a smaller time step, or "
                                "-{}pc_type gamg",
                                r.reason, r.iterations, r.residual, r.rhsNorm, p, p));
    return r;
}

}  // namespace capillary
