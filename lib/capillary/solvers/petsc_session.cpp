#include "capillary/solvers/petsc_session.h"

#include "capillary/core/error.h"

#include <fmt/format.h>

#include <cctype>

namespace capillary {

void petscCheck(PetscErrorCode code, const char* what) {
    if (code == 0) return;
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    throw Error("PETSc", fmt::format("{} failed with error {} ({})", what, int(code),
                                     text ? text : "unknown"));
}

SplitArguments splitPetscArguments(int argc, char** argv) {
    SplitArguments split;
    split.driver.push_back(argv[0]);
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool petscStyle = a.size() > 1 && a[0] == '-' && std::isalpha(a[1]) && a != "-h";
        if (!split.petsc.empty() || petscStyle)
            split.petsc.push_back(a);
        else
            split.driver.push_back(a);
    }
    return split;
}

std::vector<std::string> unusedPetscOptions(const std::vector<std::string>& given) {
    std::vector<std::string> unused;
    for (const std::string& a : given) {
        if (a.size() < 2 || a[0] != '-' || !std::isalpha(a[1])) continue;  // a value
        PetscBool used = PETSC_TRUE;
        if (PetscOptionsUsed(nullptr, a.c_str() + 1, &used) == 0 && !used) unused.push_back(a);
    }
    return unused;
}

PetscSession::PetscSession(const std::vector<std::string>& options) : storage_(options) {
    storage_.insert(storage_.begin(), "capillary");
    for (auto& s : storage_) argv_.push_back(s.data());
    argv_.push_back(nullptr);
    int argc = int(storage_.size());
    char** argv = argv_.data();
    CAPILLARY_PETSC(PetscInitialize(&argc, &argv, nullptr, nullptr));
}

PetscSession::~PetscSession() { PetscFinalize(); }

int PetscSession::rank() {
    PetscMPIInt r = 0;
    MPI_Comm_rank(PETSC_COMM_WORLD, &r);
    return r;
}

int PetscSession::size() {
    PetscMPIInt s = 1;
    MPI_Comm_size(PETSC_COMM_WORLD, &s);
    return s;
}

}  // namespace capillary
