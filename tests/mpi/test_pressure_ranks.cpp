// The pressure and viscosity systems solved on `mpiexec -n 2` equal the ones solved on 1
// rank to 1e-8.
//
// Why: DESIGN builds the linear systems as global PETSc objects from the first line
// (each rank assembles the rows of its ownership range), so the answer must not depend
// on the rank count beyond solver tolerance. A splash (a ball thrown into a pool past a
// sphere collider, ~17 k fluid cells: free surface, solid fractions and a moving body all
// enter the matrix) is advanced two substeps, then u* = u + g dt is projected with
// projectPressure on PETSC_COMM_WORLD at rtol 1e-12 (unpreconditioned residual).
//
// Two ctest steps share files: pressure_mpirun1 (1 rank) writes its solution with
// --write=STEM, pressure_mpirun2 (2 ranks) writes its own and compares with
// --compare=STEM. The solution is taken in double precision from the KSP itself
// (-pressure_ksp_view_solution binary:…, set for the last solve only) because
// PressureResult.pressure is a FloatGrid, whose rounding (~6e-8) alone exceeds 1e-8;
// the float grid (STEM.cells.txt) checks that both runs have the same fluid cells with
// the same rows. Asserted: max |p2 − p1| / max |p1| < 1e-8 (double), < 1e-6 (float
// grid). At rtol 1e-12 the solves differ by ~cond(A)·1e-12; the state before the solve
// also went through two substep solves at rtol 1e-12 on the given rank count.
#include "capillary/core/scene.h"
#include "capillary/sim/simulation.h"
#include "capillary/solvers/petsc_session.h"
#include "capillary/solvers/pressure_projection.h"
#include "capillary/solvers/viscosity_solve.h"

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>
#include <petscvec.h>
#include <petscviewer.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <tuple>

using namespace capillary;

namespace {
std::string writeStem, compareStem;  // from --write=STEM / --compare=STEM

const char* kScene = R"(
domain: {min: [0, 0, 0], max: [0.04, 0.03, 0.04], dx: 0.001}
fluid:
  bodies:
    - box: {min: [0, 0, 0], max: [0.04, 0.01, 0.04]}
    - sphere: {center: [0.015, 0.018, 0.02], radius: 0.005, velocity: [0.3, -1.0, 0.1]}
colliders:
  - sphere: {center: [0.028, 0.009, 0.02], radius: 0.005}
solver: {pressure_rtol: 1.0e-12}
)";

using Key = std::tuple<int, int, int>;

// The solution vector written by -pressure_ksp_view_solution binary:<path>.
Vec loadSolution(const std::string& path) {
    PetscViewer viewer;
    Vec v;
    CAPILLARY_PETSC(PetscViewerBinaryOpen(PETSC_COMM_WORLD, path.c_str(), FILE_MODE_READ, &viewer));
    CAPILLARY_PETSC(VecCreate(PETSC_COMM_WORLD, &v));
    CAPILLARY_PETSC(VecLoad(v, viewer));
    PetscViewerDestroy(&viewer);
    return v;
}
// max |x − ref| / max |ref| of two solution files of the same length, and max |ref|.
struct Difference {
    double relative, refMax;
    PetscInt size, refSize;
};
Difference compareSolutions(const std::string& refPath, const std::string& path) {
    Vec ref = loadSolution(refPath), x = loadSolution(path);
    Difference d{0, 0, 0, 0};
    CAPILLARY_PETSC(VecGetSize(ref, &d.refSize));
    CAPILLARY_PETSC(VecGetSize(x, &d.size));
    if (d.size == d.refSize) {
        PetscReal refMax = 0, dMax = 0;
        CAPILLARY_PETSC(VecNorm(ref, NORM_INFINITY, &refMax));
        CAPILLARY_PETSC(VecAXPY(x, -1.0, ref));
        CAPILLARY_PETSC(VecNorm(x, NORM_INFINITY, &dMax));
        d.refMax = double(refMax);
        d.relative = double(dMax / refMax);
    }
    VecDestroy(&ref);
    VecDestroy(&x);
    return d;
}
}  // namespace

TEST(PressureRanks, SameSolutionOnAnyRankCount) {
    Simulation sim(loadSceneFromString(kScene, "<test_pressure_ranks>"));
    for (int i = 0; i < 2; ++i) {
        const SubstepStats s = sim.substep(sim.nextTimeStep(1.0));
        std::printf(
            "substep %ld: dt %.3g s, %zu particles, %ld fluid cells, %d pressure iterations\n",
            long(s.step), s.dt, s.particles, long(s.fluidCells), s.pressureIterations);
    }

    PressureInputs in = sim.pressureInputs(sim.lastDt());
    in.solve.rtol = 1e-12;
    MacVelocity u = sim.velocity().deepCopy();
    for (auto it = u.comp[1]->beginValueOn(); it; ++it)
        it.setValue(float(it.getValue() - 9.81 * in.dt));
    const int rank = PetscSession::rank(), size = PetscSession::size();
    const std::string solution =
        (size == 1 ? writeStem : compareStem) + ".mpirun" + std::to_string(size) + ".bin";
    CAPILLARY_PETSC(PetscOptionsSetValue(nullptr, "-pressure_ksp_view_solution",
                                         ("binary:" + solution).c_str()));
    const PressureResult r = projectPressure(in, u);
    CAPILLARY_PETSC(PetscOptionsClearValue(nullptr, "-pressure_ksp_view_solution"));
    ASSERT_TRUE(r.solve.success) << "rows " << r.rows << ": " << r.solve.reason;

    std::map<Key, double> p;
    double pMax = 0;
    for (auto it = r.pressure->cbeginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        p[{c.x(), c.y(), c.z()}] = it.getValue();
        pMax = std::max(pMax, std::abs(double(it.getValue())));
    }
    std::printf("[rank %d/%d] rows %ld, iterations %d, residual %.3e of %.3e, max |p| %.6g Pa\n",
                rank, size, long(r.rows), r.solve.iterations, r.solve.residual, r.solve.rhsNorm,
                pMax);
    ASSERT_GT(r.rows, 10000);
    ASSERT_EQ(long(p.size()), long(r.rows));
    ASSERT_GT(pMax, 1.0);

    if (!writeStem.empty() && rank == 0) {
        std::FILE* f = std::fopen((writeStem + ".cells.txt").c_str(), "w");
        ASSERT_NE(f, nullptr) << writeStem;
        std::fprintf(f, "# ranks %d rows %ld\n", size, long(r.rows));
        for (const auto& [k, v] : p)
            std::fprintf(f, "%d %d %d %.17g\n", std::get<0>(k), std::get<1>(k), std::get<2>(k), v);
        std::fclose(f);
    }
    if (!compareStem.empty()) {
        ASSERT_GE(size, 2) << "the comparison is meant to run on more than one rank";
        std::ifstream f(compareStem + ".cells.txt");
        ASSERT_TRUE(f) << "no reference " << compareStem << ".cells.txt (run pressure_mpirun1)";
        std::string header;
        std::getline(f, header);
        std::map<Key, double> ref;
        int i, j, k;
        double v;
        while (f >> i >> j >> k >> v) ref[{i, j, k}] = v;
        ASSERT_EQ(ref.size(), p.size()) << "different fluid cells on " << size << " ranks";
        double refMax = 0, diff = 0;
        for (const auto& [key, value] : ref) {
            auto it = p.find(key);
            ASSERT_NE(it, p.end()) << "fluid cell missing on " << size << " ranks";
            refMax = std::max(refMax, std::abs(value));
            diff = std::max(diff, std::abs(it->second - value));
        }
        std::printf("[rank %d/%d] float grid: max |p%d - p1| / max |p1| = %.3e (tolerance 1e-6)\n",
                    rank, size, size, diff / refMax);
        EXPECT_LT(diff / refMax, 1e-6);

        const Difference d = compareSolutions(compareStem + ".mpirun1.bin", solution);
        ASSERT_EQ(d.size, d.refSize);
        std::printf(
            "[rank %d/%d] KSP solution: max |p%d - p1| / max |p1| = %.3e (tolerance 1e-8)\n", rank,
            size, size, d.relative);
        EXPECT_LT(d.relative, 1e-8);
    }
}

// The viscosity system (solvers/viscosity_solve.h) of the same splash with μ = 0.01 Pa·s,
// advanced two substeps (with viscosity) on the given rank count, then u* = u + g dt
// solved at rtol 1e-12. Its rows are numbered the same on every rank count (voxel order,
// leaf by leaf), so the KSP solutions (written by -viscosity_ksp_view_solution) compare
// entry by entry: max |u2 − u1| / max |u1| < 1e-8.
TEST(ViscosityRanks, SameSolutionOnAnyRankCount) {
    Simulation sim(loadSceneFromString(kScene, "<test_pressure_ranks>",
                                       {"fluid.viscosity=0.01", "solver.viscosity_rtol=1e-12"}));
    for (int i = 0; i < 2; ++i) sim.substep(sim.nextTimeStep(1.0));
    ViscosityInputs in = sim.viscosityInputs(sim.lastDt());
    MacVelocity u = sim.velocity().deepCopy();
    for (auto it = u.comp[1]->beginValueOn(); it; ++it)
        it.setValue(float(it.getValue() - 9.81 * in.dt));
    const int rank = PetscSession::rank(), size = PetscSession::size();
    const std::string solution =
        (size == 1 ? writeStem : compareStem) + ".viscosity.mpirun" + std::to_string(size) + ".bin";
    CAPILLARY_PETSC(PetscOptionsSetValue(nullptr, "-viscosity_ksp_view_solution",
                                         ("binary:" + solution).c_str()));
    const ViscosityResult r = solveViscosity(in, u);
    CAPILLARY_PETSC(PetscOptionsClearValue(nullptr, "-viscosity_ksp_view_solution"));
    std::printf("[rank %d/%d] viscosity rows %ld, iterations %d, residual %.3e of %.3e\n", rank,
                size, long(r.rows), r.solve.iterations, r.solve.residual, r.solve.rhsNorm);
    ASSERT_GT(r.rows, 30000);
    if (compareStem.empty()) return;
    ASSERT_GE(size, 2) << "the comparison is meant to run on more than one rank";
    const Difference d = compareSolutions(compareStem + ".viscosity.mpirun1.bin", solution);
    ASSERT_EQ(d.size, d.refSize) << "different viscosity unknowns on " << size << " ranks";
    std::printf(
        "[rank %d/%d] viscosity KSP solution: max |u%d - u1| / max |u1| = %.3e "
        "(tolerance 1e-8)\n",
        rank, size, size, d.relative);
    ASSERT_GT(d.refMax, 0.1);
    EXPECT_LT(d.relative, 1e-8);
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    std::vector<std::string> petsc;  // everything that is not ours goes to PETSc
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a.rfind("--write=", 0) == 0)
            writeStem = a.substr(8);
        else if (a.rfind("--compare=", 0) == 0)
            compareStem = a.substr(10);
        else
            petsc.push_back(a);
    }
    capillary::PetscSession session(petsc);
    openvdb::initialize();
    return RUN_ALL_TESTS();
}
