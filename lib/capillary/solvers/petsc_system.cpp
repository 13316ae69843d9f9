#include "capillary/solvers/petsc_system.h"

#include "capillary/solvers/petsc_session.h"

namespace capillary {

PetscSystem::PetscSystem(int64_t rows, int diagNonzeros, int offDiagNonzeros) {
    PetscInt nLocal = PETSC_DECIDE, nGlobal = PetscInt(rows);
    CAPILLARY_PETSC(PetscSplitOwnership(PETSC_COMM_WORLD, &nLocal, &nGlobal));
    PetscInt start = 0;
    CAPILLARY_PETSC(MPI_Scan(&nLocal, &start, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
    rStart_ = int64_t(start - nLocal);
    rEnd_ = int64_t(start);
    CAPILLARY_PETSC(MatCreateAIJ(PETSC_COMM_WORLD, nLocal, nLocal, nGlobal, nGlobal, diagNonzeros,
                                 nullptr, offDiagNonzeros, nullptr, &A_));
    CAPILLARY_PETSC(MatSetOption(A_, MAT_SPD, PETSC_TRUE));
    CAPILLARY_PETSC(MatCreateVecs(A_, &x_, &b_));
}

PetscSystem::~PetscSystem() {
    if (xAllArray_) VecRestoreArrayRead(xAll_, &xAllArray_);
    if (toAll_) VecScatterDestroy(&toAll_);
    if (xAll_) VecDestroy(&xAll_);
    if (nullspace_) MatNullSpaceDestroy(&nullspace_);
    if (x_) VecDestroy(&x_);
    if (b_) VecDestroy(&b_);
    if (A_) MatDestroy(&A_);
}

void PetscSystem::setRow(int64_t row, int n, const PetscInt* cols, const PetscScalar* vals,
                         double rhs) {
    const PetscInt r = PetscInt(row);
    CAPILLARY_PETSC(MatSetValues(A_, 1, &r, n, cols, vals, INSERT_VALUES));
    CAPILLARY_PETSC(VecSetValue(b_, r, rhs, INSERT_VALUES));
}

void PetscSystem::assemble() {
    CAPILLARY_PETSC(MatAssemblyBegin(A_, MAT_FINAL_ASSEMBLY));
    CAPILLARY_PETSC(MatAssemblyEnd(A_, MAT_FINAL_ASSEMBLY));
    CAPILLARY_PETSC(VecAssemblyBegin(b_));
    CAPILLARY_PETSC(VecAssemblyEnd(b_));
}

void PetscSystem::setConstantNullSpace() {
    CAPILLARY_PETSC(MatNullSpaceCreate(PETSC_COMM_WORLD, PETSC_TRUE, 0, nullptr, &nullspace_));
    CAPILLARY_PETSC(MatSetNullSpace(A_, nullspace_));
    CAPILLARY_PETSC(MatNullSpaceRemove(nullspace_, b_));
}

const PetscScalar* PetscSystem::gatherSolution() {
    if (xAllArray_) return xAllArray_;
    CAPILLARY_PETSC(VecScatterCreateToAll(x_, &toAll_, &xAll_));
    CAPILLARY_PETSC(VecScatterBegin(toAll_, x_, xAll_, INSERT_VALUES, SCATTER_FORWARD));
    CAPILLARY_PETSC(VecScatterEnd(toAll_, x_, xAll_, INSERT_VALUES, SCATTER_FORWARD));
    CAPILLARY_PETSC(VecGetArrayRead(xAll_, &xAllArray_));
    return xAllArray_;
}

}  // namespace capillary
