// capillary-bench-pressure — time the pressure solve: BoomerAMG-CG against Jacobi-CG and
// ICC-CG (and AMG variants, GAMG) on the system the solver really assembles.
//
// Description:
//   For each N, a unit box of N³ cells holds a water sphere (radius 0.35 m, centred) in
//   free fall around a static solid bead (a sphere collider, radius 0.1 m, at the centre):
//   nothing below the drop, gravity on. capillary::Simulation seeds 8 particles per cell
//   and builds φf, the band, face weights and the fluid cell index; then, once per method,
//   a copy of its velocity gets gravity·dt (dt = 1e-3 s) on v — the bead's faces stop that
//   flow, so the divergence is real — and capillary::projectPressure assembles and solves
//   equation (1) at rtol 1e-8. Methods switch through PETSc options on the prefix
//   "pressure_" (see --methods). Hitting the iteration cap is reported, not thrown.
//   Writes a Markdown table (or CSV if FILE ends in .csv).
//
// Sample runs:
//   capillary-bench-pressure                                       # 32,64,128,256; amg,jacobi,icc
//   capillary-bench-pressure --sizes 32,64 --methods amg,jacobi --out /tmp/b.md
//   capillary-bench-pressure --sizes 128 --methods amg,amg-agg0,amg-st25,amg-pmis,gamg
//   capillary-bench-pressure --sizes 64 -pressure_ksp_view          # extra PETSc options
#include "bench_common.h"
#include "capillary/core/error.h"
#include "capillary/core/scene.h"
#include "capillary/sim/simulation.h"
#include "capillary/solvers/petsc_session.h"
#include "capillary/solvers/pressure_projection.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <openvdb/openvdb.h>
#include <openvdb/tree/LeafManager.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <cctype>
#include <fstream>
#include <map>

namespace {

using Options = std::vector<std::pair<std::string, std::string>>;  // without "-pressure_"

// Each method is what it sets on top of linear_solve.cpp's defaults (CG + BoomerAMG).
const std::map<std::string, Options> kMethods = {
    {"amg", {}},
    {"jacobi", {{"pc_type", "jacobi"}}},
    {"icc", {{"pc_type", "icc"}}},
    {"gamg", {{"pc_type", "gamg"}}},
    {"amg-agg0", {{"pc_hypre_boomeramg_agg_nl", "0"}}},
    {"amg-st25", {{"pc_hypre_boomeramg_strong_threshold", "0.25"}}},
    {"amg-pmis", {{"pc_hypre_boomeramg_coarsen_type", "PMIS"}}},
    {"amg-unprec", {{"ksp_norm_type", "unpreconditioned"}}},
    {"jacobi-unprec", {{"pc_type", "jacobi"}, {"ksp_norm_type", "unpreconditioned"}}},
};

using capillary::bench::buildSimulation;
using capillary::bench::peakRssGiB;
using capillary::bench::since;
using capillary::bench::threadCpuSeconds;

struct Row {
    int n = 0;
    std::string method, status;
    int64_t rows = 0;
    int iterations = 0;
    double setup = 0, solve = 0, wall = 0, cpu = 0, residual = 0, rhsNorm = 0, divBefore = 0,
           divAfter = 0;
};

}  // namespace

int main(int argc, char** argv) {
    // 1. Command line: ours first, PETSc's from the first single-dash option on.
    auto [ours, petsc] = capillary::splitPetscArguments(argc, argv);
    CLI::App app{"capillary-bench-pressure: time the pressure solve per method and size"};
    std::vector<int> sizes{32, 64, 128, 256};
    std::vector<std::string> methods{"amg", "jacobi", "icc"};
    std::string out = "bench-pressure.md";
    int maxIt = 20000;
    double dt = 1e-3;
    app.add_option("--sizes", sizes, "cells per side")->delimiter(',');
    app.add_option("--methods", methods,
                   "amg, jacobi, icc, gamg, amg-agg0, amg-st25, "
                   "amg-pmis, amg-unprec, jacobi-unprec")
        ->delimiter(',');
    app.add_option("--out", out, "Markdown (or .csv) table of the results");
    app.add_option("--max-it", maxIt, "KSP iteration cap (reported as not converged)");
    app.add_option("--dt", dt, "time step (s)");
    std::vector<char*> ourArgv;
    for (auto& s : ours) ourArgv.push_back(s.data());
    CLI11_PARSE(app, int(ourArgv.size()), ourArgv.data());
    for (const auto& m : methods)
        if (!kMethods.count(m)) {
            fmt::print(stderr, "capillary-bench-pressure: error: unknown method '{}'\n", m);
            return 1;
        }

    std::vector<Row> results;
    try {
        capillary::PetscSession session(petsc);
        openvdb::initialize();
        // A capped solve ends as CONVERGED_ITS (reported below) instead of throwing.
        CAPILLARY_PETSC(PetscOptionsSetValue(nullptr, "-pressure_ksp_converged_maxits", "1"));

        for (const int n : sizes) {
            // 2. The scene and the simulation state (particles, φf, band, weights, index).
            const auto simulation = buildSimulation(n);
            const capillary::Simulation& sim = *simulation;
            auto t0 = std::chrono::steady_clock::now();

            capillary::PressureInputs in = sim.pressureInputs(dt);
            in.solve.maxIterations = maxIt;

            for (const auto& m : methods) {
                // 3. u* = u + g dt (on v, as particlesToGrid does), fresh for each method.
                capillary::MacVelocity u = sim.velocity().deepCopy();
                const float dv = float(sim.scene().gravity[1] * dt);
                openvdb::tree::LeafManager<openvdb::FloatTree> leaves(u.comp[1]->tree());
                leaves.foreach ([dv](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
                    for (auto it = leaf.beginValueOn(); it; ++it) it.setValue(it.getValue() + dv);
                });
                Row r;
                r.n = n;
                r.method = m;
                r.divBefore = capillary::maxFluidDivergence(in, u);

                // 4. This method's options, solve, then clear them (defaults come back).
                for (const auto& [k, v] : kMethods.at(m))
                    CAPILLARY_PETSC(
                        PetscOptionsSetValue(nullptr, ("-pressure_" + k).c_str(), v.c_str()));
                t0 = std::chrono::steady_clock::now();
                const double cpu0 = threadCpuSeconds();
                try {
                    const capillary::PressureResult p = capillary::projectPressure(in, u);
                    r.rows = p.rows;
                    r.iterations = p.solve.iterations;
                    r.setup = p.solve.setupSeconds;
                    r.solve = p.solve.solveSeconds;
                    r.residual = p.solve.residual;
                    r.rhsNorm = p.solve.rhsNorm;
                    r.status = p.solve.reason == "CONVERGED_ITS"
                                   ? fmt::format("not converged in {} iterations", r.iterations)
                                   : p.solve.reason;
                    r.divAfter = capillary::maxFluidDivergence(in, u);
                } catch (const capillary::Error& e) {
                    r.rows = sim.fluidCells().size();
                    r.solve = since(t0);
                    r.status = fmt::format("failed ({:.1f} s): {}", r.solve, e.what());
                }
                r.wall = since(t0);
                r.cpu = threadCpuSeconds() - cpu0;
                for (const auto& kv : kMethods.at(m))
                    CAPILLARY_PETSC(
                        PetscOptionsClearValue(nullptr, ("-pressure_" + kv.first).c_str()));
                fmt::print(stderr,
                           "  {:>13}: {} its, setup {:.2f} s, solve {:.2f} s (call {:.2f} s "
                           "wall, {:.2f} s CPU), residual {:.2e} (rhs {:.2e}), max|div| "
                           "{:.2e} -> {:.2e} 1/s, {}; peak RSS {:.2f} GiB\n",
                           m, r.iterations, r.setup, r.solve, r.wall, r.cpu, r.residual, r.rhsNorm,
                           r.divBefore, r.divAfter, r.status, peakRssGiB());
                results.push_back(r);
            }
        }
    } catch (const std::exception& e) {
        fmt::print(stderr, "capillary-bench-pressure: error: {}\n", e.what());
        return 1;
    }

    // 5. The table.
    const bool csv = out.size() > 4 && out.substr(out.size() - 4) == ".csv";
    std::ofstream f(out);
    if (csv)
        f << "N,method,unknowns,iterations,setup_s,solve_s,s_per_M_unknowns,call_wall_s,"
             "call_cpu_s,residual,rhs_norm,max_div_before,max_div_after,status\n";
    else
        f << "| N³ | method | unknowns | iterations | setup s | solve s | s / M unknowns | "
             "CPU/wall | final residual | max\\|div\\| before → after (1/s) | status |\n"
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
    for (const Row& r : results) {
        const double perM = (r.setup + r.solve) / (double(r.rows) * 1e-6);
        if (csv)
            f << fmt::format(
                "{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3e},{:.3e},{:.3e},"
                "{:.3e},\"{}\"\n",
                r.n, r.method, r.rows, r.iterations, r.setup, r.solve, perM, r.wall, r.cpu,
                r.residual, r.rhsNorm, r.divBefore, r.divAfter, r.status);
        else
            f << fmt::format(
                "| {} | {} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2e} | "
                "{:.1e} → {:.1e} | {} |\n",
                r.n, r.method, r.rows, r.iterations, r.setup, r.solve, perM,
                r.wall > 0 ? r.cpu / r.wall : 0.0, r.residual, r.divBefore, r.divAfter, r.status);
    }
    fmt::print(stderr, "capillary-bench-pressure: {} rows in {}\n", results.size(), out);
    return 0;
}
