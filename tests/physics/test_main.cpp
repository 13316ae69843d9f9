// GoogleTest main that brings PETSc (and MPI) up once for the whole test binary.
#include "capillary/solvers/petsc_session.h"

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    capillary::PetscSession petsc(std::vector<std::string>{});
    openvdb::initialize();
    return RUN_ALL_TESTS();
}
