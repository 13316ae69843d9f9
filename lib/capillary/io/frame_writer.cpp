#include "capillary/io/frame_writer.h"

#include "capillary/core/error.h"
#include "capillary/levelset/fluid_sdf.h"
#include "capillary/sim/simulation.h"

#include <fmt/format.h>
#include <openvdb/io/File.h>

#include <filesystem>

namespace capillary {

std::string frameFileName(int frame) { return fmt::format("frame.{:04d}.vdb", frame); }

void writeFrame(const std::string& dir, int frame, const Simulation& sim) {
    namespace fs = std::filesystem;
    const fs::path final = fs::path(dir) / frameFileName(frame);
    const fs::path tmp = fs::path(dir) / (frameFileName(frame) + ".tmp");
    openvdb::GridPtrVec grids;
    openvdb::FloatGrid::Ptr surface = sim.fluidSdf().deepCopy();
    surface->setName("surface");
    surface->setGridClass(openvdb::GRID_LEVEL_SET);
    grids.push_back(surface);
    grids.push_back(sim.pressure().deepCopy());
    grids.push_back(makePointDataGrid(sim.geometry(), sim.particles(), /*withVelocity=*/true));
    if (sim.scene().output.diagnosticGrids) {
        auto add = [&](const openvdb::FloatGrid* grid, const char* name) {
            if (!grid) return;
            openvdb::FloatGrid::Ptr copy = grid->deepCopy();
            copy->setName(name);
            grids.push_back(copy);
        };
        add(&sim.wettedFluidSdf(), "surface_wetted");
        add(sim.curvature(), "curvature");
        add(sim.curvatureAcrossWalls(), "curvature_across_walls");
    }
    try {
        openvdb::io::File file(tmp.string());
        file.write(grids);
        file.close();
        fs::rename(tmp, final);
    } catch (const std::exception& e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw Error(final.string(), fmt::format("cannot write frame: {}", e.what()));
    }
}

}  // namespace capillary
