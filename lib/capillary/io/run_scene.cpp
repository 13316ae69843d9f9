#include "capillary/io/run_scene.h"

#include "capillary/core/error.h"
#include "capillary/io/frame_writer.h"
#include "capillary/solvers/petsc_session.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>

namespace capillary {

namespace {
std::string clock(double s) {
    const int t = int(std::lround(std::max(0.0, s)));
    return fmt::format("{:02d}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
}
}  // namespace

RunTotals runScene(const Scene& scene, const RunOptions& options) {
    namespace fs = std::filesystem;
    const bool root = PetscSession::rank() == 0;
    // Frame N is at N/fps (tools rely on it), so a run shorter than one frame would
    // simulate nothing: say so before anything is written.
    if (scene.time.end * scene.time.fps < 1 - 1e-9)
        throw Error(scene.sourceFile + ": time.end",
                    fmt::format("{} s is shorter than one frame (1/fps = {:.6g} s): nothing "
                                "would be simulated",
                                scene.time.end, 1.0 / scene.time.fps));
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    Simulation sim(scene);  // before any output exists: a failure here writes nothing
    if (root) {
        std::error_code ec;
        fs::create_directories(options.outDir, ec);
        if (ec)
            throw Error(options.outDir,
                        fmt::format("cannot create output folder: {}", ec.message()));
    }

    const double frameLength = 1.0 / scene.time.fps;
    const int frames = int(std::floor(scene.time.end * scene.time.fps + 1e-9));
    RunTotals totals;
    std::unique_ptr<StatsCsv> stats;
    if (root) {
        stats = std::make_unique<StatsCsv>((fs::path(options.outDir) / "stats.csv").string());
        writeFrame(options.outDir, 0, sim);
    }
    for (int frame = 1; frame <= frames; ++frame) {
        const double frameTime = frame * frameLength;
        int substeps = 0;
        while (sim.time() < frameTime - 1e-12 * frameLength) {
            const TimeStep ts = sim.nextTimeStep(frameTime - sim.time());
            const SubstepStats s = sim.substep(ts);
            ++substeps;
            totals.stageSeconds += s.seconds;
            if (stats) stats->append(s);
            if (root && !options.quiet) {
                const double done = sim.time() / scene.time.end;
                fmt::print(stderr,
                           "\rframe {}/{}  substep {:4d}  t={:.4f} s  dt={:.2e} s ({})  "
                           "particles {}  pressure its {}  ETA {}   ",
                           frame, frames, substeps, sim.time(), s.dt, stepLimitName(s.limit),
                           s.particles, s.pressureIterations,
                           clock(elapsed() * (1 - done) / std::max(done, 1e-9)));
            }
        }
        totals.substeps += substeps;
        if (root && !options.quiet)
            fmt::print(stderr, "\nframe {} done: {} substeps\n", frame, substeps);
        if (root && frame % scene.output.every == 0) writeFrame(options.outDir, frame, sim);
    }
    totals.frames = frames;
    totals.wallSeconds = elapsed();
    if (root) {
        stats->close();
        writeRunJson((fs::path(options.outDir) / "run.json").string(), scene, options.petscOptions,
                     totals);
    }
    return totals;
}

}  // namespace capillary
