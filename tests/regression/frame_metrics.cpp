// capillary-frame-metrics FRAME.vdb — prints the particle metrics of a frame as JSON:
//   {"particles": N, "centroid": [x, y, z], "max_speed": s, "mean_speed": s}
// (world units, from the `particles` PointDataGrid and its `v` attribute). A helper of
// run_case.py: Debian's pyopenvdb cannot read PointDataGrids.
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: capillary-frame-metrics FRAME.vdb\n");
        return 2;
    }
    using namespace openvdb;
    initialize();
    try {
        io::File file(argv[1]);
        file.open();
        auto grid = gridPtrCast<points::PointDataGrid>(file.readGrid("particles"));
        if (!grid) throw std::runtime_error("'particles' is not a PointDataGrid");
        const math::Transform& xform = grid->transform();
        Vec3d sum(0.0);
        double maxSpeed = 0, sumSpeed = 0;
        int64_t n = 0;
        for (auto leaf = grid->tree().cbeginLeaf(); leaf; ++leaf) {
            points::AttributeHandle<Vec3f> pos(leaf->constAttributeArray("P"));
            const bool hasV = leaf->hasAttribute("v");
            std::unique_ptr<points::AttributeHandle<Vec3f>> vel;
            if (hasV) vel.reset(new points::AttributeHandle<Vec3f>(leaf->constAttributeArray("v")));
            for (auto vox = leaf->cbeginValueOn(); vox; ++vox)
                for (auto idx = leaf->beginIndexVoxel(vox.getCoord()); idx; ++idx) {
                    const Vec3d ijk = vox.getCoord().asVec3d() + Vec3d(pos.get(*idx));
                    sum += xform.indexToWorld(ijk);
                    if (vel) {
                        const double s = vel->get(*idx).length();
                        maxSpeed = std::max(maxSpeed, s);
                        sumSpeed += s;
                    }
                    ++n;
                }
        }
        const Vec3d c = n ? sum / double(n) : sum;
        std::printf(
            "{\"particles\": %ld, \"centroid\": [%.12g, %.12g, %.12g], "
            "\"max_speed\": %.12g, \"mean_speed\": %.12g}\n",
            long(n), c[0], c[1], c[2], maxSpeed, n ? sumSpeed / double(n) : 0.0);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "capillary-frame-metrics: %s: %s\n", argv[1], e.what());
        return 1;
    }
    return 0;
}
