#include "capillary/io/run_record.h"

#include "capillary/core/error.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <openvdb/version.h>
#include <petscversion.h>
#include <tbb/global_control.h>

#include <filesystem>

namespace capillary {

StatsCsv::StatsCsv(const std::string& path) : path_(path), tmp_(path + ".tmp"), out_(tmp_) {
    if (!out_) throw Error(path, "cannot open for writing");
    out_ << "step,time,dt,dt_limit,particles,fluid_cells,volume,liquid_volume,kinetic_energy,max_"
            "speed,"
            "pressure_iterations,pressure_residual,viscosity_iterations,reseed_added,"
            "reseed_relocated,emitted,band_voxels";
    for (int i = 0; i < int(Stage::Count); ++i) out_ << ",seconds_" << stageName(Stage(i));
    out_ << '\n';
}

void StatsCsv::append(const SubstepStats& s) {
    out_ << fmt::format(
        "{},{:.9g},{:.9g},{},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.6g},{},{},{},{},{}", s.step,
        s.time, s.dt, stepLimitName(s.limit), s.particles, s.fluidCells, s.volume, s.liquidVolume,
        s.kineticEnergy, s.maxSpeed, s.pressureIterations, s.pressureResidual,
        s.viscosityIterations, s.reseedAdded, s.reseedRelocated, s.emitted, s.bandVoxels);
    for (double t : s.seconds.seconds) out_ << fmt::format(",{:.6g}", t);
    out_ << '\n';
}

void StatsCsv::close() {
    out_.close();
    std::filesystem::rename(tmp_, path_);
}

void writeRunJson(const std::string& path, const Scene& scene,
                  const std::vector<std::string>& petscOptions, const RunTotals& totals) {
    nlohmann::json j;
    j["capillary"] = CAPILLARY_VERSION;
    j["scene_file"] = scene.sourceFile;
    j["scene"] = scene.resolvedYaml;
    j["petsc_options"] = petscOptions;
    j["versions"] = {{"petsc", fmt::format("{}.{}.{}", PETSC_VERSION_MAJOR, PETSC_VERSION_MINOR,
                                           PETSC_VERSION_SUBMINOR)},
                     {"openvdb", OPENVDB_LIBRARY_VERSION_STRING}};
    j["threads"] = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    nlohmann::json stages;
    for (int i = 0; i < int(Stage::Count); ++i)
        stages[stageName(Stage(i))] = totals.stageSeconds.seconds[size_t(i)];
    j["totals"] = {{"wall_seconds", totals.wallSeconds},
                   {"substeps", totals.substeps},
                   {"frames", totals.frames},
                   {"stage_seconds", stages}};
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) throw Error(path, "cannot open for writing");
        out << j.dump(2) << '\n';
    }
    std::filesystem::rename(tmp, path);
}

}  // namespace capillary
