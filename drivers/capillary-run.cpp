// capillary-run — simulate a scene and write its frames.
//
// Description:
//   Reads a YAML scene (SI units; `--help-scene` lists every key), runs it and writes
//   DIR/frame.NNNN.vdb (level set `surface`, points `particles`), DIR/stats.csv and
//   DIR/run.json. With no scene it runs the built-in default (a dam break around a
//   sphere, about a minute on one core).
//
// Sample runs:
//   capillary-run                                   # built-in default scene into ./out
//   capillary-run cases/dam-break/scene.yaml --out /tmp/dam --set solver.cfl=0.5
//   capillary-run scene.yaml -pressure_ksp_monitor -pressure_pc_type gamg -log_view
//   capillary-run scene.yaml --threads 1            # one TBB thread (default: all cores)
//   capillary-run --help-scene --format markdown > docs/scene-reference.md
//
// PETSc options (anything from the first single-dash option on, e.g. -pressure_…,
// -log_view) are passed to PETSc; they come after the driver's own arguments.
#include "capillary/core/error.h"
#include "capillary/core/scene.h"
#include "capillary/io/run_scene.h"
#include "capillary/solvers/petsc_session.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <openvdb/openvdb.h>
#include <tbb/global_control.h>

#include <cctype>
#include <memory>

int main(int argc, char** argv) {
    // 1. Split the command line: ours first, PETSc's from the first single-dash option.
    auto [ours, petsc] = capillary::splitPetscArguments(argc, argv);
    for (const std::string& a : petsc)
        if (a.rfind("--", 0) == 0) {
            fmt::print(stderr,
                       "capillary-run: error: driver option {} after the PETSc options; "
                       "put the scene and --options first, PETSc options last\n",
                       a);
            return 2;
        }

    // 2. Our arguments.
    CLI::App app{"capillary-run: simulate a capillary scene"};
    std::string scenePath, outDir, helpFormat = "text";
    std::vector<std::string> overrides;
    bool quiet = false, helpScene = false;
    int threads = 0;
    app.add_option("scene", scenePath, "scene YAML file (default: the built-in dam break)");
    app.add_option("--out", outDir, "output folder (default: the scene's output.dir)");
    app.add_option("--set", overrides, "override a scene key: key.path=value (repeatable)")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    app.footer(
        "PETSc options (-pressure_ksp_monitor, -pressure_pc_type gamg, -log_view, ...)\n"
        "come after the driver's own arguments and are passed to PETSc.");
    app.add_flag("--quiet", quiet, "no progress on stderr");
    app.add_option("--threads", threads,
                   "TBB threads per rank (default 0: every core; results are bit-identical "
                   "on any count)")
        ->check(CLI::NonNegativeNumber);
    CLI::Option* helpSceneFlag =
        app.add_flag("--help-scene", helpScene, "list every scene key with unit, default and help");
    app.add_option("--format", helpFormat,
                   "--help-scene as text (one key a line) or markdown (docs/scene-reference.md)")
        ->check(CLI::IsMember({"text", "markdown"}))
        ->needs(helpSceneFlag)
        ->capture_default_str();
    std::vector<char*> ourArgv;
    for (auto& s : ours) ourArgv.push_back(s.data());
    CLI11_PARSE(app, int(ourArgv.size()), ourArgv.data());
    if (helpScene) {
        fmt::print("{}", helpFormat == "markdown" ? capillary::sceneSchemaMarkdown()
                                                  : capillary::sceneSchemaHelp());
        return 0;
    }

    std::unique_ptr<tbb::global_control> threadLimit;
    if (threads > 0)
        threadLimit = std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, size_t(threads));

    try {
        // 3. PETSc and MPI, then the scene (validated before anything is written).
        capillary::PetscSession session(petsc);
        openvdb::initialize();
        const capillary::Scene scene =
            scenePath.empty() ? capillary::loadSceneFromString(capillary::defaultSceneYaml(),
                                                               "<built-in>", overrides)
                              : capillary::loadScene(scenePath, overrides);
        if (outDir.empty()) outDir = scene.output.dir;

        // 4. Run.
        const capillary::RunTotals t = capillary::runScene(scene, {outDir, quiet, petsc});
        if (capillary::PetscSession::rank() == 0) {
            fmt::print(stderr, "capillary-run: {} frames, {} substeps in {:.1f} s; output in {}\n",
                       t.frames, t.substeps, t.wallSeconds, outDir);
            for (const std::string& name : capillary::unusedPetscOptions(petsc))
                fmt::print(stderr,
                           "capillary-run: warning: PETSc option {} was never used "
                           "(misspelt? see -help)\n",
                           name);
        }
    } catch (const capillary::Error& e) {
        fmt::print(stderr, "capillary-run: error: {}\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "capillary-run: error: {}\n", e.what());
        return 1;
    }
    return 0;
}
