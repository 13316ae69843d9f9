// drivers/bench_common.h — what the solver benchmarks share: their scene, its simulation
// state, and their clocks.
#pragma once

#include "capillary/core/scene.h"
#include "capillary/sim/simulation.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <memory>
#include <string>

namespace capillary::bench {

// A water sphere (R = 0.35 m) around a static solid bead (R = 0.1 m) in a unit box of
// n³ cells, gravity on: the pressure and viscosity benchmarks' scene.
inline std::string sceneYaml(int n) {
    return fmt::format(R"(domain: {{min: [0, 0, 0], max: [1, 1, 1], dx: {}}}
gravity: [0, -9.81, 0]
fluid:
  bodies:
    - sphere: {{center: [0.5, 0.5, 0.5], radius: 0.35}}
colliders:
  - sphere: {{center: [0.5, 0.5, 0.5], radius: 0.1}}
)",
                       1.0 / n);
}

inline double peakRssGiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / (1024.0 * 1024.0);
}

// CPU seconds of the calling thread (PETSc and hypre run on it): against wall time it
// tells how much of a core the solve had on a shared machine.
inline double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

inline double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The simulation state of sceneYaml(n) (particles, φf, band, weights, fluid cells) that
// a benchmark solves on; its build time and size go to stderr.
inline std::unique_ptr<const Simulation> buildSimulation(int n) {
    const Scene scene = loadSceneFromString(sceneYaml(n), fmt::format("<bench {}^3>", n));
    const auto t0 = std::chrono::steady_clock::now();
    auto sim = std::make_unique<const Simulation>(scene);
    fmt::print(
        stderr,
        "N={}: Simulation built in {:.1f} s: {} particles, {} fluid cells, peak RSS {:.2f} GiB\n",
        n, since(t0), sim->particles().size(), sim->fluidCells().size(), peakRssGiB());
    return sim;
}

}  // namespace capillary::bench
