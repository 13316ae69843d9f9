// capillary/solvers/petsc_system.h — one SPD system A x = b on PETSC_COMM_WORLD, the
// part the pressure and viscosity solves share.
//
//   PetscSystem sys(N, /*diagNonzeros=*/7, /*offDiagNonzeros=*/6);
//   for (rows r in [sys.rowStart(), sys.rowEnd())) sys.setRow(r, n, cols, vals, rhs);
//   sys.assemble();
//   SolveResult s = solveSpd(sys.A(), sys.b(), sys.x(), options);
//   const PetscScalar* x = sys.gatherSolution();   // every rank gets all N values
//
// Rows are split over the ranks by PetscSplitOwnership; each rank sets only its own.
// The object owns every PETSc handle it creates, so an exception (a failed solve)
// releases them too. Simplification: the simulation state is replicated on every rank,
// so the solution is gathered to every rank (gatherSolution).
#pragma once

#include <petscmat.h>

#include <cstdint>

namespace capillary {

class PetscSystem {
public:
    PetscSystem(int64_t rows, int diagNonzeros, int offDiagNonzeros);
    ~PetscSystem();
    PetscSystem(const PetscSystem&) = delete;
    PetscSystem& operator=(const PetscSystem&) = delete;

    int64_t rowStart() const { return rStart_; }
    int64_t rowEnd() const { return rEnd_; }

    void setRow(int64_t row, int n, const PetscInt* cols, const PetscScalar* vals, double rhs);
    void assemble();
    // Pressure determined up to a constant (no Dirichlet row anywhere): tell the KSP.
    void setConstantNullSpace();

    Mat A() const { return A_; }
    Vec b() const { return b_; }
    Vec x() const { return x_; }
    // The whole solution on every rank; valid until the object dies.
    const PetscScalar* gatherSolution();

private:
    int64_t rStart_ = 0, rEnd_ = 0;
    Mat A_ = nullptr;
    Vec b_ = nullptr, x_ = nullptr, xAll_ = nullptr;
    VecScatter toAll_ = nullptr;
    MatNullSpace nullspace_ = nullptr;
    const PetscScalar* xAllArray_ = nullptr;
};

}  // namespace capillary
