#include "capillary/io/frame_writer.h"

#include "capillary/core/error.h"
#include "capillary/levelset/fluid_sdf.h"
#include "capillary/sim/simulation.h"

#include <fmt/format.h>
#include <openvdb/io/File.h>

#include <array>
#include <filesystem>

namespace capillary {

std::string frameFileName(int frame) { return fmt::format("frame.{:04d}.vdb", frame); }

namespace {

// u at the cell centres of the band: each component the mean of its two faces,
// u_a(ijk) = ½ (u_a(ijk − ½e_a) + u_a(ijk + ½e_a)) (grid/mac_velocity.h).
openvdb::Vec3SGrid::Ptr cellCentredVelocity(const Simulation& sim) {
    const MacVelocity& u = sim.velocity();
    auto out = openvdb::Vec3SGrid::create(openvdb::Vec3s(0));
    out->setTransform(sim.pressure().transform().copy());
    out->setName("velocity");
    out->setVectorType(openvdb::VEC_CONTRAVARIANT_RELATIVE);
    if (!u.comp[0]) return out;
    out->tree().topologyUnion(u.comp[0]->tree());
    std::array<openvdb::FloatGrid::ConstAccessor, 3> acc{u.comp[0]->getConstAccessor(),
                                                         u.comp[1]->getConstAccessor(),
                                                         u.comp[2]->getConstAccessor()};
    for (auto it = out->beginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        openvdb::Vec3s v;
        for (int a = 0; a < 3; ++a) {
            openvdb::Coord up = c;
            up[a] += 1;
            v[a] = 0.5f * (acc[a].getValue(c) + acc[a].getValue(up));
        }
        it.setValue(v);
    }
    return out;
}

}  // namespace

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
        grids.push_back(cellCentredVelocity(sim));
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
