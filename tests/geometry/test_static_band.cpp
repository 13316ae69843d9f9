// A static mesh collider's band follows the fluid without growing beyond it
// (SolidSet::moveStatic): when the fluid leaves the covered region the band is rebuilt
// over the old region and the new fluid grown by one leaf (8 voxels) — the old region is
// not grown again, and while the fluid stays inside it the band is kept. A pour down
// head.off found both broken: a rebuild every substep, each growing the region by 8 more
// voxels (the whole domain after 35 substeps, 22 s per substep).
#include "mesh_test_util.h"

#include "capillary/core/scene.h"
#include "capillary/geometry/solid_set.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace capillary {
namespace {

TEST(StaticMeshBand, FollowsTheFluidWithoutCompoundingItsMargin) {
    // A plate 100 voxels long (dx = 1 mm, top at y = 0); the "fluid" is one voxel above
    // it, moved 10 voxels along x six times: every move leaves the covered region.
    std::vector<meshtest::Vec3d> v;
    std::vector<meshtest::Tri> f;
    meshtest::boxMesh({-0.05, -0.004, -0.01}, {0.05, 0, 0.01}, v, f);
    const std::string mesh = meshtest::writeOff("static-band-plate.off", v, f);
    const Scene scene = loadSceneFromString(fmt::format(R"(
domain: {{min: [-0.06, -0.01, -0.02], max: [0.06, 0.01, 0.02], dx: 0.001}}
colliders:
  - mesh: {{file: {}}}
)",
                                                        mesh),
                                            "<static band test>");
    const GridGeometry g(scene.domain.min, scene.domain.max, scene.domain.dx);
    SolidSet solids(scene.colliders, g);
    const openvdb::Coord first = g.transform()->worldToIndexCellCentered({-0.03, 0.0005, 0});
    int rebuilds = 0;
    openvdb::FloatGrid::ConstPtr previous;
    for (int step = 0; step < 6; ++step) {
        auto where = openvdb::MaskGrid::create(false);
        where->setTransform(g.transform());
        where->tree().setValueOn(first.offsetBy(10 * step, 0, 0));
        solids.moveTo(0, 0, *where);
        rebuilds += solids.meshPhi(0) != previous;
        previous = solids.meshPhi(0);
    }
    EXPECT_EQ(rebuilds, 6);
    // The fluid back inside the covered region: the band is kept (the difference tree of
    // that test keeps empty nodes, so a test of empty() said "outside" every substep).
    {
        auto where = openvdb::MaskGrid::create(false);
        where->setTransform(g.transform());
        where->tree().setValueOn(first.offsetBy(25, 0, 0));
        where->tree().setValueOn(first.offsetBy(3, 0, 0));
        solids.moveTo(0, 0, *where);
        EXPECT_EQ(solids.meshPhi(0), previous) << "rebuilt although the fluid stayed inside";
    }
    // Covered: x from the first voxel − 8 to the last + 8, and buildBand computes that
    // region grown by ceil(band) + 1 = 4 voxels; compounded, the first position would
    // have grown by 6 × 8 voxels (to the plate's end at −50 voxels from the centre).
    const openvdb::CoordBBox active = solids.meshPhi(0)->evalActiveVoxelBoundingBox();
    const int lo = first[0] - 8 - 4, hi = first[0] + 50 + 8 + 4;
    std::printf("static band: active x %d..%d voxels, expected within %d..%d\n", active.min()[0],
                active.max()[0], lo, hi);
    EXPECT_GE(active.min()[0], lo);
    EXPECT_LE(active.max()[0], hi);
    // And it covers every position the fluid visited (the band reaches the plate).
    EXPECT_LE(active.min()[0], first[0] - 8);
    EXPECT_GE(active.max()[0], first[0] + 50 + 8);
}

}  // namespace
}  // namespace capillary
