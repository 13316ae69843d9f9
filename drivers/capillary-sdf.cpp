// capillary-sdf — a mesh collider's signed distance band and velocity as a VDB file.
//
// Description:
//   Reads MESH (OFF, OBJ, PLY, STL) through CGAL with the checks of
//   geometry/triangle_mesh.h, places it at scale·x + offset (metres), and writes FILE.vdb
//   with a FloatGrid level set `collider` (world units, negative inside, active in the
//   band |φ| < band·dx; geometry/mesh_sdf.h) and a Vec3fGrid `velocity` (m/s, at voxel
//   centres) on the same active voxels. Voxel centres sit at integer multiples of dx.
//   With --sequence FIRST:LAST, MESH is a printf pattern with one integer field
//   (head.%04d.obj) and frame k is shown at (k − FIRST)/fps (--fps); every frame is read
//   and checked for the first frame's topology (geometry/collider_motion.h). The
//   collider is built as the simulation's stage 1 builds it (DESIGN.md): the mesh at
//   T + DT (--time, --dt) and the velocity forward-differenced over [T, T + DT],
//   (x(T + DT) − x(T))/DT at each voxel's closest surface point — zero for a single
//   static mesh. With --local-box only the band within that box (plus the band) is built,
//   the fluid-local band of a run. Errors exit 1 with the message and write nothing (the
//   file is written under a temporary name and renamed when complete).
//
// Sample runs:
//   capillary-sdf build/data/meshes/man.off --scale 1.8 --dx 0.001 --out man.vdb
//   capillary-sdf head.off --scale 0.0135 --dx 0.0004 --band 3 --out head.vdb
//   capillary-sdf man.off --scale 1.8 --dx 0.0005 --local-box -0.05,-0.05,0.8,0.05,0.05,0.9 --out l.vdb
//   capillary-sdf 'head.%04d.obj' --sequence 1:48 --fps 24 --time 0.5 --scale 0.0135 --out h.vdb
#include "capillary/core/error.h"
#include "capillary/core/scene.h"
#include "capillary/geometry/collider_motion.h"
#include "capillary/geometry/mesh_sdf.h"
#include "capillary/geometry/triangle_mesh.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <openvdb/openvdb.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace {

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The default forward-difference step: one substep of ten at 24 frames per second.
constexpr double kDefaultDt = 1.0 / (24.0 * 10.0);

// "FIRST:LAST" → the frame range of a mesh sequence.
capillary::MeshSource::Sequence parseSequence(const std::string& text, double fps) {
    capillary::MeshSource::Sequence q;
    char tail = 0;
    CAPILLARY_REQUIRE(std::sscanf(text.c_str(), "%d:%d%c", &q.first, &q.last, &tail) == 2,
                      "--sequence",
                      fmt::format("expected FIRST:LAST (two integers), got \"{}\"", text));
    q.fps = fps;
    return q;
}

// Point velocities forward-differenced over [t, t + dt] (m/s).
std::vector<openvdb::Vec3d> forwardVelocity(const capillary::ColliderMotion& motion, double t,
                                            double dt) {
    const std::vector<openvdb::Vec3d> p0 = motion.pointsAt(t), p1 = motion.pointsAt(t + dt);
    std::vector<openvdb::Vec3d> v(p0.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = (p1[i] - p0[i]) / dt;
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"capillary-sdf: a triangle mesh collider's signed distance band as VDB"};
    std::string meshPath, out;
    double dx = 0.001, band = 3, scale = 1;
    std::vector<double> offset{0, 0, 0}, localBox;
    bool quiet = false;
    std::string sequence;
    double fps = 24, time = 0, dt = kDefaultDt;
    app.add_option("MESH", meshPath,
                   "mesh file: .off, .obj, .ply, .stl (with --sequence a printf "
                   "pattern with one integer field, head.%04d.obj)")
        ->required();
    auto* seqOpt =
        app.add_option("--sequence", sequence, "FIRST:LAST: MESH is a numbered sequence of frames");
    app.add_option("--fps", fps, "frames per second of the sequence")
        ->check(CLI::PositiveNumber)
        ->needs(seqOpt);
    app.add_option("--time", time, "build the collider at T + DT (s)");
    app.add_option("--dt", dt, "forward-difference step DT (s): velocity = (x(T + DT) - x(T)) / DT")
        ->check(CLI::PositiveNumber);
    app.add_option("--dx", dx, "voxel size (m)")->check(CLI::PositiveNumber);
    app.add_option("--band", band, "band half-width (voxels, >= 1)")
        ->check(CLI::Range(1.0, 1000.0));
    app.add_option("--scale", scale, "world = scale * file + offset")->check(CLI::PositiveNumber);
    app.add_option("--offset", offset, "x,y,z (m)")->delimiter(',')->expected(3);
    app.add_option("--local-box", localBox,
                   "xmin,ymin,zmin,xmax,ymax,zmax (m): build the band "
                   "only near this box (the fluid-local band)")
        ->delimiter(',')
        ->expected(6);
    app.add_option("--out", out, "output .vdb")->required();
    app.add_flag("--quiet", quiet, "no progress on stderr");
    CLI11_PARSE(app, argc, argv);

    namespace fs = std::filesystem;
    const fs::path tmp = fs::path(out).string() + ".tmp";
    try {
        openvdb::initialize();
        auto t0 = std::chrono::steady_clock::now();
        capillary::MeshSource source;
        source.file = meshPath;
        source.scale = scale;
        source.offset = {offset[0], offset[1], offset[2]};
        if (!sequence.empty()) {
            source.isSequence = true;
            source.sequence = parseSequence(sequence, fps);
        }
        CAPILLARY_REQUIRE(std::isfinite(time), "--time", "must be finite");
        const capillary::ColliderMotion motion(source, "MESH");
        std::vector<openvdb::Vec3d> pointVelocity = forwardVelocity(motion, time, dt);
        capillary::TriangleMesh mesh = motion.meshAt(time + dt);
        capillary::checkPlausibleSize(mesh, dx);
        const double tLoad = since(t0);
        const openvdb::BBoxd b = mesh.bounds();
        if (!quiet)
            fmt::print(stderr,
                       "capillary-sdf: {}: {} points, {} triangles ({} zero-area faces removed), "
                       "bounds at t = {:.6g} s [{:.4g} {:.4g} {:.4g}]..[{:.4g} {:.4g} {:.4g}] m, "
                       "max point speed {:.4g} m/s, read in {:.2f} s\n",
                       meshPath, mesh.points.size(), mesh.triangles.size(),
                       mesh.removedZeroAreaFaces, time + dt, b.min()[0], b.min()[1], b.min()[2],
                       b.max()[0], b.max()[1], b.max()[2], motion.maxPointSpeed(time, time + dt),
                       tLoad);

        t0 = std::chrono::steady_clock::now();
        capillary::MeshSdf sdf(std::move(mesh));
        const double tTree = since(t0);
        if (!quiet)
            fmt::print(stderr,
                       "capillary-sdf: AABB tree in {:.2f} s; mesh is {} ({} border edges)\n",
                       tTree, sdf.isClosed() ? "closed" : "open", sdf.borderEdges());

        auto transform = openvdb::math::Transform::createLinearTransform(dx);
        openvdb::MaskGrid::Ptr where;
        if (!localBox.empty()) {
            where = openvdb::MaskGrid::create();
            where->setTransform(transform->copy());
            const openvdb::Coord lo =
                transform->worldToIndexCellCentered({localBox[0], localBox[1], localBox[2]});
            const openvdb::Coord hi =
                transform->worldToIndexCellCentered({localBox[3], localBox[4], localBox[5]});
            CAPILLARY_REQUIRE(lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2], "--local-box",
                              "needs min <= max on every axis");
            where->tree().denseFill(openvdb::CoordBBox(lo, hi), true, true);
        }
        capillary::BandStats stats;
        capillary::SurfaceFields fields;
        fields.pointVelocity = &pointVelocity;
        openvdb::FloatGrid::Ptr phi = sdf.buildBand(*transform, band, where.get(), &stats, &fields);
        openvdb::Vec3fGrid::Ptr velocity = fields.velocity;
        phi->setName("collider");
        if (!quiet)
            fmt::print(
                stderr,
                "capillary-sdf: band {} voxels at dx {} m: {} active voxels, {} candidate leaves "
                "({} skipped), {} queries ({} signed by the winding number), {} rim voxels cut, "
                "{:.2f} s\n",
                band, dx, stats.activeVoxels, stats.candidateLeaves, stats.skippedLeaves,
                stats.queries, stats.windingSigns, stats.rimCutVoxels, stats.seconds);

        velocity->setName("velocity");  // at voxel centres (not staggered), m/s

        openvdb::GridPtrVec grids{phi, velocity};
        {
            openvdb::io::File file(tmp.string());
            file.write(grids);
            file.close();
        }
        fs::rename(tmp, out);
        if (!quiet) fmt::print(stderr, "capillary-sdf: wrote {}\n", out);
        return 0;
    } catch (const std::exception& e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        fmt::print(stderr, "capillary-sdf: error: {}\n", e.what());
        return 1;
    }
}
