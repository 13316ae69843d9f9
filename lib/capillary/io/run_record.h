// capillary/io/run_record.h — stats.csv (a row per substep) and run.json (the run).
//
// stats.csv columns: step,time,dt,dt_limit,particles,fluid_cells,volume (inside the
//   level set), liquid_volume (the particles' region, sim/simulation.h),kinetic_energy,
//   max_speed,pressure_iterations,pressure_residual,viscosity_iterations,reseed_added,
//   reseed_relocated, emitted (particles added by fluid.emitters), band_voxels (active
//   voxels of the substep's band), then one column per stage: seconds_<stage>.
// run.json: {"capillary": version, "scene": <resolved scene as YAML text>, "scene_file",
//   "petsc_options": [...], "versions": {petsc, openvdb, ...}, "ranks", "threads",
//   "totals": {"wall_seconds", "substeps", "frames", "stage_seconds": {...}}}.
// Both are written to a temporary name and renamed when complete.
#pragma once

#include "capillary/sim/simulation.h"

#include <fstream>
#include <string>
#include <vector>

namespace capillary {

class StatsCsv {
public:
    explicit StatsCsv(const std::string& path);
    void append(const SubstepStats& s);
    void close();  // flushes and renames into place

private:
    std::string path_, tmp_;
    std::ofstream out_;
};

struct RunTotals {
    double wallSeconds = 0;
    int64_t substeps = 0;
    int frames = 0;
    StageTimes stageSeconds;
};

void writeRunJson(const std::string& path, const Scene& scene,
                  const std::vector<std::string>& petscOptions, const RunTotals& totals);

}  // namespace capillary
