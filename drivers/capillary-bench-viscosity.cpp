// capillary-bench-viscosity — time the variational viscosity solve (Batty & Bridson 2008)
// per preconditioner, against the pressure solve on the same state.
//
// Description:
//   The scene is capillary-bench-pressure's: for each N, a unit box of N³ cells holds a
//   water sphere (radius 0.35 m, centred) in free fall around a static solid bead (a
//   sphere collider, radius 0.1 m, at the centre), gravity on. capillary::Simulation
//   seeds 8 particles per cell and builds φf, the band, face weights and the fluid cell
//   index; u* is a copy of its velocity plus gravity·dt on v (dt = 1e-3 s). The bead's
//   no-slip faces shear that flow, so the viscous step has a boundary layer to solve.
//   Per N: once capillary::projectPressure on a copy of u* (the pressure benchmark's
//   system, default BoomerAMG-CG at the scene's pressure rtol, 1e-8); then, per μ (see
//   --mus) and per method, capillary::solveViscosity on a fresh copy of u* with
//   sim.viscosityInputs(dt) and in.viscosity = μ, at the scene's viscosity rtol (1e-6).
//   Methods switch through PETSc options on the prefix "viscosity_" (see --methods),
//   set before and cleared after each solve. Before the timed solves of each N, one
//   untimed pressure and viscosity solve warm up the allocator and hypre (--no-warmup).
//   Hitting the iteration cap is reported, not thrown. Writes a Markdown table (or CSV
//   if FILE ends in .csv) and prints it.
//
//   The "assembly s" column is the call's wall time minus KSPSetUp and KSPSolve: the
//   control-volume fractions, numbering, rows, PETSc assembly and the write-back.
//   "max|u − u_ref|" compares each method's velocity with the first converged method's
//   at the same N and μ, over the open faces (not a wall, centre outside the bead) and
//   over the liquid ones (φf < 0 between the face's two cells); "max|u − u*|" is how much
//   the viscous step changed the velocity on the open faces. ‖r‖/‖b‖ is KSP's norm (the
//   true residual, linear_solve.cpp's default) over the right-hand side's.
//
//   Nodal coarsening: BoomerAMG's nodal mode needs the unknowns grouped in nodes of a
//   fixed size (PETSc passes the matrix block size as hypre's num_functions). The MAC
//   unknowns are ordered voxel by voxel (u, v, w) but not every voxel has all three, so
//   the viscosity matrix has block size 1; "amg-nodal" runs nodal_coarsen on it as it is
//   (hypre then forms its nodal strength matrix from |a_ij| of 1×1 "nodes").
//   "amg-nodal-nf3" additionally forces -pc_hypre_boomeramg_numfunctions 3, which makes
//   hypre label row i as function i mod 3 — wrong for this layout, shown only to measure
//   it. hypre 2.26 segfaults on it when the row count is not a multiple of 3 (seen at
//   128³), so the driver skips it then (it needs an earlier method to count the rows).
//
// Sample runs:
//   capillary-bench-viscosity              # 64,128; μ 1e-3,1; amg,amg-nodal,gamg,jacobi
//   capillary-bench-viscosity --sizes 32 --mus 1 --methods amg,jacobi --out /tmp/v.md
//   capillary-bench-viscosity --sizes 64 --methods amg,amg-nodal-nf3,icc --max-it 2000
//   capillary-bench-viscosity --sizes 64,128 --mus 100,1000 --methods amg,gamg,jacobi,icc
//   capillary-bench-viscosity --sizes 64 --mus 1 --methods amg \
//       -viscosity_pc_hypre_boomeramg_print_statistics 1       # extra PETSc options
#include "bench_common.h"
#include "capillary/core/error.h"
#include "capillary/core/scene.h"
#include "capillary/sim/simulation.h"
#include "capillary/solvers/petsc_session.h"
#include "capillary/solvers/pressure_projection.h"
#include "capillary/solvers/viscosity_solve.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <openvdb/openvdb.h>
#include <openvdb/tree/LeafManager.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace {

using Options = std::vector<std::pair<std::string, std::string>>;  // without "-viscosity_"

// Each method is what it sets on top of linear_solve.cpp's defaults (CG + BoomerAMG).
const std::map<std::string, Options> kMethods = {
    {"amg", {}},
    {"amg-nodal", {{"pc_hypre_boomeramg_nodal_coarsen", "1"}}},
    {"amg-nodal-nf3",
     {{"pc_hypre_boomeramg_nodal_coarsen", "1"}, {"pc_hypre_boomeramg_numfunctions", "3"}}},
    {"gamg", {{"pc_type", "gamg"}}},
    {"jacobi", {{"pc_type", "jacobi"}}},
    {"icc", {{"pc_type", "icc"}}},
};

using capillary::bench::buildSimulation;
using capillary::bench::peakRssGiB;
using capillary::bench::since;
using capillary::bench::threadCpuSeconds;

// max |a − b| over the active faces of a that are not solid (not a domain wall, centre
// outside the colliders), b read at the same faces: over all of them, and over the
// liquid ones (φf < 0 averaged over the face's two cells).
struct Difference {
    double open = 0, liquid = 0;
};

Difference maxDifference(const capillary::Simulation& sim, const capillary::MacVelocity& a,
                         const capillary::MacVelocity& b) {
    const capillary::GridGeometry& g = sim.geometry();
    auto phi = sim.fluidSdf().getConstAccessor();
    Difference d;
    for (int c = 0; c < 3; ++c) {
        auto acc = b.comp[size_t(c)]->getConstAccessor();
        for (auto it = a.comp[size_t(c)]->cbeginValueOn(); it; ++it) {
            const openvdb::Coord x = it.getCoord();
            if (g.isWallFace(x, c) || sim.solids().phi(g.faceCenter(x, c)) <= 0) continue;
            const double e = std::abs(double(*it) - double(acc.getValue(x)));
            d.open = std::max(d.open, e);
            openvdb::Coord lo = x;
            lo[c] -= 1;
            if (phi.getValue(x) + phi.getValue(lo) < 0) d.liquid = std::max(d.liquid, e);
        }
    }
    return d;
}

struct Row {
    int n = 0;
    std::string system, method, status;
    double mu = 0, rtol = 0;
    int64_t rows = 0;
    int iterations = 0;
    double assembly = 0, setup = 0, solve = 0, wall = 0, cpu = 0, residual = 0, rhsNorm = 0;
    double pressureSeconds = 0;  // setup + solve of this N's pressure row
    // m/s, NaN when not measured: the viscous change max|u − u*| (open faces), and
    // max|u − u_ref| over the open and the liquid faces.
    double change = NAN, diffRef = NAN, diffRefLiquid = NAN;
    bool converged = false, ran = true;
};

std::string dashIfNan(double v, const char* format) {
    return std::isnan(v) ? std::string("—") : fmt::format(fmt::runtime(format), v);
}

}  // namespace

int main(int argc, char** argv) {
    // 1. Command line: ours first, PETSc's from the first single-dash option on.
    auto [ours, petsc] = capillary::splitPetscArguments(argc, argv);
    CLI::App app{
        "capillary-bench-viscosity: time the viscosity solve per method, size and "
        "viscosity, against the pressure solve"};
    std::vector<int> sizes{64, 128};
    std::vector<double> mus{1e-3, 1.0};
    std::vector<std::string> methods{"amg", "amg-nodal", "gamg", "jacobi"};
    std::string out = "bench-viscosity.md";
    int maxIt = 5000;
    double dt = 1e-3;
    app.add_option("--sizes", sizes, "cells per side")->delimiter(',');
    app.add_option("--mus", mus, "viscosities μ (Pa·s)")->delimiter(',');
    app.add_option("--methods", methods, "amg, amg-nodal, amg-nodal-nf3, gamg, jacobi, icc")
        ->delimiter(',');
    app.add_option("--out", out, "Markdown (or .csv) table of the results");
    app.add_option("--max-it", maxIt,
                   "KSP iteration cap of both systems (reported as not converged)");
    app.add_option("--dt", dt, "time step (s)");
    bool warmup = true;
    app.add_flag("!--no-warmup", warmup, "skip the untimed warm-up solves per N");
    std::vector<char*> ourArgv;
    for (auto& s : ours) ourArgv.push_back(s.data());
    CLI11_PARSE(app, int(ourArgv.size()), ourArgv.data());
    for (const auto& m : methods)
        if (!kMethods.count(m)) {
            fmt::print(stderr, "capillary-bench-viscosity: error: unknown method '{}'\n", m);
            return 1;
        }

    std::vector<Row> results;
    try {
        capillary::PetscSession session(petsc);
        openvdb::initialize();
        // A capped solve ends as CONVERGED_ITS (reported below) instead of throwing.
        CAPILLARY_PETSC(PetscOptionsSetValue(nullptr, "-pressure_ksp_converged_maxits", "1"));
        CAPILLARY_PETSC(PetscOptionsSetValue(nullptr, "-viscosity_ksp_converged_maxits", "1"));

        for (const int n : sizes) {
            // 2. The scene and the simulation state (particles, φf, band, weights, index).
            const auto simulation = buildSimulation(n);
            const capillary::Simulation& sim = *simulation;
            auto t0 = std::chrono::steady_clock::now();

            // 3. u* = u + g dt (on v, as particlesToGrid does); every solve gets a copy.
            capillary::MacVelocity ustar = sim.velocity().deepCopy();
            const float dv = float(sim.scene().gravity[1] * dt);
            openvdb::tree::LeafManager<openvdb::FloatTree> leaves(ustar.comp[1]->tree());
            leaves.foreach ([dv](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
                for (auto it = leaf.beginValueOn(); it; ++it) it.setValue(it.getValue() + dv);
            });

            // 4. Untimed warm-up: one pressure and one viscosity solve (defaults, first μ).
            //    The first call of each pays the allocator's and hypre's first-touch costs
            //    (about 0.2 s at 64³), which a run pays once, not every substep.
            if (warmup) try {
                    capillary::MacVelocity u = ustar.deepCopy();
                    capillary::projectPressure(sim.pressureInputs(dt), u);
                    u = ustar.deepCopy();
                    capillary::ViscosityInputs in = sim.viscosityInputs(dt);
                    in.viscosity = mus.empty() ? 1e-3 : mus.front();
                    capillary::solveViscosity(in, u);
                } catch (const capillary::Error&) {
                    // a capped solve is not thrown; a failure is timed and reported below
                }

            // 5. The pressure solve on the same state (defaults: BoomerAMG-CG, rtol 1e-8).
            double pressureSeconds = NAN;
            int64_t rowsSeen = 0;  // viscosity unknowns at this N (the same for every μ)
            {
                capillary::PressureInputs in = sim.pressureInputs(dt);
                in.solve.maxIterations = maxIt;
                capillary::MacVelocity u = ustar.deepCopy();
                Row r;
                r.n = n;
                r.system = "pressure";
                r.method = "amg";
                r.rtol = in.solve.rtol;
                r.rows = int64_t(sim.fluidCells().size());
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
                    r.converged = p.solve.reason != "CONVERGED_ITS";
                    r.status = r.converged
                                   ? p.solve.reason
                                   : fmt::format("not converged in {} iterations", r.iterations);
                    pressureSeconds = r.setup + r.solve;
                } catch (const capillary::Error& e) {
                    r.solve = since(t0);
                    r.status = fmt::format("failed ({:.1f} s): {}", r.solve, e.what());
                }
                r.wall = since(t0);
                r.cpu = threadCpuSeconds() - cpu0;
                r.assembly = r.wall - r.setup - r.solve;
                r.pressureSeconds = pressureSeconds;
                fmt::print(
                    stderr,
                    "  pressure amg (rtol {:.0e}): {} rows, {} its, assembly {:.2f} s, setup "
                    "{:.2f} s, solve {:.2f} s ({:.2f} s CPU / {:.2f} s wall), |r|/|b| "
                    "{:.2e}, {}\n",
                    r.rtol, r.rows, r.iterations, r.assembly, r.setup, r.solve, r.cpu, r.wall,
                    r.rhsNorm > 0 ? r.residual / r.rhsNorm : 0.0, r.status);
                results.push_back(r);
            }

            for (const double mu : mus) {
                capillary::ViscosityInputs in = sim.viscosityInputs(dt);
                in.viscosity = mu;
                in.solve.maxIterations = maxIt;
                std::optional<capillary::MacVelocity> reference;  // the first converged method
                const size_t firstRow = results.size();

                for (const auto& m : methods) {
                    capillary::MacVelocity u = ustar.deepCopy();
                    Row r;
                    r.n = n;
                    r.system = "viscosity";
                    r.method = m;
                    r.mu = mu;
                    r.rtol = in.solve.rtol;
                    r.pressureSeconds = pressureSeconds;

                    // hypre's nodal set-up with num_functions 3 reads past its arrays (SEGV
                    // at 128³) unless the rows come in whole nodes of 3; never risk it.
                    const Options& opts = kMethods.at(m);
                    const bool forcesNodes =
                        std::any_of(opts.begin(), opts.end(), [](const auto& kv) {
                            return kv.first == "pc_hypre_boomeramg_numfunctions";
                        });
                    if (forcesNodes && (rowsSeen == 0 || rowsSeen % 3 != 0)) {
                        r.rows = rowsSeen;
                        r.ran = false;
                        r.status = rowsSeen == 0
                                       ? "skipped: run a method before it to count the unknowns"
                                       : fmt::format(
                                             "skipped: {} unknowns are not a multiple of 3 "
                                             "(hypre crashes, SEGV)",
                                             rowsSeen);
                        fmt::print(stderr, "  viscosity mu={:g} {:>13}: {}\n", mu, m, r.status);
                        results.push_back(r);
                        continue;
                    }

                    // 6. This method's options, solve, then clear them (defaults come back).
                    for (const auto& [k, v] : kMethods.at(m))
                        CAPILLARY_PETSC(
                            PetscOptionsSetValue(nullptr, ("-viscosity_" + k).c_str(), v.c_str()));
                    t0 = std::chrono::steady_clock::now();
                    const double cpu0 = threadCpuSeconds();
                    try {
                        const capillary::ViscosityResult v = capillary::solveViscosity(in, u);
                        r.rows = v.rows;
                        rowsSeen = v.rows;
                        r.iterations = v.solve.iterations;
                        r.setup = v.solve.setupSeconds;
                        r.solve = v.solve.solveSeconds;
                        r.residual = v.solve.residual;
                        r.rhsNorm = v.solve.rhsNorm;
                        r.converged = v.solve.reason != "CONVERGED_ITS";
                        r.status = r.converged ? v.solve.reason
                                               : fmt::format("not converged in {} iterations",
                                                             r.iterations);
                    } catch (const capillary::Error& e) {
                        r.solve = since(t0);
                        r.status = fmt::format("failed ({:.1f} s): {}", r.solve, e.what());
                    }
                    r.wall = since(t0);
                    r.cpu = threadCpuSeconds() - cpu0;
                    r.assembly = r.wall - r.setup - r.solve;
                    for (const auto& kv : kMethods.at(m))
                        CAPILLARY_PETSC(
                            PetscOptionsClearValue(nullptr, ("-viscosity_" + kv.first).c_str()));
                    if (r.rows > 0) {
                        r.change = maxDifference(sim, u, ustar).open;
                        if (reference) {
                            const Difference d = maxDifference(sim, u, *reference);
                            r.diffRef = d.open;
                            r.diffRefLiquid = d.liquid;
                        } else if (r.converged) {
                            reference = std::move(u);
                            r.diffRef = r.diffRefLiquid = 0;
                        }
                    }
                    fmt::print(
                        stderr,
                        "  viscosity mu={:g} {:>13} (rtol {:.0e}): {} rows, {} its, assembly "
                        "{:.2f} s, setup {:.2f} s, solve {:.2f} s ({:.2f} s CPU / {:.2f} s "
                        "wall), |r|/|b| {:.2e}, max|u-u*| {:.2e}, max|u-u_ref| {:.2e} (liquid "
                        "{:.2e}), {}; "
                        "peak RSS {:.2f} GiB\n",
                        mu, m, r.rtol, r.rows, r.iterations, r.assembly, r.setup, r.solve, r.cpu,
                        r.wall, r.rhsNorm > 0 ? r.residual / r.rhsNorm : 0.0, r.change, r.diffRef,
                        r.diffRefLiquid, r.status, peakRssGiB());
                    results.push_back(r);
                }
                // A failed solve returns no row count; every method has the same system.
                for (size_t i = firstRow; i < results.size(); ++i)
                    if (results[i].rows == 0) results[i].rows = rowsSeen;
            }
        }
    } catch (const std::exception& e) {
        fmt::print(stderr, "capillary-bench-viscosity: error: {}\n", e.what());
        return 1;
    }

    // 7. The table.
    const bool csv = out.size() > 4 && out.substr(out.size() - 4) == ".csv";
    std::ostringstream f;
    if (csv)
        f << "N,system,mu_Pa_s,method,rtol,unknowns,iterations,assembly_s,setup_s,solve_s,"
             "s_per_M_unknowns,vs_pressure,call_wall_s,call_cpu_s,residual,rhs_norm,"
             "max_change,max_diff_ref,max_diff_ref_liquid,status\n";
    else
        f << "| N³ | system | μ (Pa·s) | method | rtol | unknowns | iterations | assembly s | "
             "setup s | solve s | s / M unknowns | (setup+solve) / pressure's | CPU/wall | "
             "‖r‖/‖b‖ | max\\|u − u*\\| (m/s) | max\\|u − u_ref\\| open / liquid faces (m/s) | "
             "status |\n"
             "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const Row& r : results) {
        const double perM =
            r.ran && r.rows > 0 ? (r.setup + r.solve) / (double(r.rows) * 1e-6) : NAN;
        const double ratio =
            r.ran && r.pressureSeconds > 0 ? (r.setup + r.solve) / r.pressureSeconds : NAN;
        const double rel = r.rhsNorm > 0 ? r.residual / r.rhsNorm : NAN;
        const std::string mu = r.system == "pressure" ? "—" : fmt::format("{:g}", r.mu);
        if (csv)
            f << fmt::format(
                "{},{},{},{},{:g},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},"
                "{:.3f},{:.3e},{:.3e},{:.3e},{:.3e},{:.3e},\"{}\"\n",
                r.n, r.system, r.system == "pressure" ? std::string() : mu, r.method, r.rtol,
                r.rows, r.iterations, r.assembly, r.setup, r.solve, perM, ratio, r.wall, r.cpu,
                r.residual, r.rhsNorm, r.change, r.diffRef, r.diffRefLiquid, r.status);
        else if (!r.ran)
            f << fmt::format(
                "| {} | {} | {} | {} | {:g} | {} | — | — | — | — | — | — | — | — | — | — "
                "| {} |\n",
                r.n, r.system, mu, r.method, r.rtol, r.rows, r.status);
        else
            f << fmt::format(
                "| {} | {} | {} | {} | {:g} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {} | "
                "{} | {:.2f} | {} | {} | {} | {} |\n",
                r.n, r.system, mu, r.method, r.rtol, r.rows, r.iterations, r.assembly, r.setup,
                r.solve, dashIfNan(perM, "{:.2f}"), dashIfNan(ratio, "{:.2f}"),
                r.wall > 0 ? r.cpu / r.wall : 0.0, dashIfNan(rel, "{:.1e}"),
                dashIfNan(r.change, "{:.1e}"),
                std::isnan(r.diffRef) ? std::string("—")
                                      : fmt::format("{:.1e} / {:.1e}", r.diffRef, r.diffRefLiquid),
                r.status);
    }
    std::ofstream(out) << f.str();
    std::cout << f.str();
    fmt::print(stderr, "capillary-bench-viscosity: {} rows in {}\n", results.size(), out);
    return 0;
}
