// capillary/solvers/petsc_session.h — PETSc/MPI initialisation for a program's lifetime.
//
//   int main(int argc, char** argv) {
//       auto [ours, petsc] = capillary::splitPetscArguments(argc, argv);
//       capillary::PetscSession session(petsc);   // PetscInitialize … PetscFinalize
//
// The driver's PETSc arguments (e.g. -pressure_ksp_monitor, -pressure_pc_type gamg,
// -log_view) are handed to PETSc here.
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

namespace capillary {

class PetscSession {
public:
    explicit PetscSession(const std::vector<std::string>& options);
    ~PetscSession();
    PetscSession(const PetscSession&) = delete;
    PetscSession& operator=(const PetscSession&) = delete;

    static int rank();
    static int size();

private:
    std::vector<std::string> storage_;
    std::vector<char*> argv_;
};

// Splits a driver's command line: the driver's own arguments (argv[0] first) up to the
// first single-dash option (-pressure_…, -log_view; not -h), PETSc's from there on.
struct SplitArguments {
    std::vector<std::string> driver, petsc;
};
SplitArguments splitPetscArguments(int argc, char** argv);

// The options among `given` (a driver's PETSc arguments) that no PETSc object read.
std::vector<std::string> unusedPetscOptions(const std::vector<std::string>& given);

// Throws capillary::Error (naming `what`) when a PETSc call returns an error code.
void petscCheck(PetscErrorCode code, const char* what);

}  // namespace capillary

#define CAPILLARY_PETSC(call) ::capillary::petscCheck((call), #call)
