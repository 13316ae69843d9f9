// A contact angle that varies over a collider (geometry/wetting.h): regions, a vertex
// file, the angle carried onto a mesh's band and moving with it, and bad vertex files.
//
// The collider is a box mesh whose top face is y = 0, |x|, |z| ≤ L. Its x = −L vertices
// get 30°, its x = +L vertices 90°: interpolated over each triangle (barycentric) the
// angle on the top face is then exactly θ(x) = 30° + 60° (x + L)/(2L), whatever the
// diagonal, and a trilinear sample of the band's voxels reproduces a linear field.
#include "mesh_test_util.h"

#include "capillary/core/scene.h"
#include "capillary/geometry/solid_set.h"
#include "capillary/geometry/wetting.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

namespace capillary {
namespace {

constexpr double kL = 0.01;     // m, half the top face's side
constexpr double kDx = kL / 8;  // m
constexpr double kRad = M_PI / 180.0;

double expectedDegrees(double x, double shift = 0) { return 30 + 60 * (x - shift + kL) / (2 * kL); }

// The box mesh |x|, |z| ≤ L, −L ≤ y ≤ 0; vertex i has x = ±L by bit 0.
std::string writePlateMesh(const std::string& name) {
    std::vector<meshtest::Vec3d> v;
    std::vector<meshtest::Tri> f;
    meshtest::boxMesh({-kL, -kL, -kL}, {kL, 0, kL}, v, f);
    return meshtest::writeOff(name, v, f);
}

Scene plateScene(const std::string& wetting) {
    const std::string mesh = writePlateMesh("wetting-plate.off");
    return loadSceneFromString(fmt::format(R"(
domain: {{min: [-0.0125, -0.005, -0.0125], max: [0.0125, 0.005, 0.0125], dx: {0}}}
colliders:
  - mesh: {{file: {1}, {2}}}
)",
                                           kDx, mesh, wetting),
                               "<wetting test>");
}

// The solids after a collider update over the whole domain.
SolidSet movedSolids(const Scene& scene, double t0, double t1) {
    const GridGeometry g(scene.domain.min, scene.domain.max, scene.domain.dx);
    SolidSet solids(scene.colliders, g);
    auto where = openvdb::MaskGrid::create(false);
    where->setTransform(g.transform());
    where->tree().denseFill(openvdb::CoordBBox(openvdb::Coord(0), g.cells() - openvdb::Coord(1)),
                            true, true);
    solids.moveTo(t0, t1, *where);
    return solids;
}

// Worst |θ read − θ expected| (deg) half a voxel beneath and above the top face, |x| ≤ L/2.
double worstTopFaceError(const SolidSet& solids, double shift = 0) {
    double worst = 0;
    for (double x = -kL / 2 + shift; x <= kL / 2 + shift; x += kDx / 3)
        for (double y : {-0.5 * kDx, 0.5 * kDx}) {
            const double theta = solids.contactAngle(openvdb::Vec3d(x, y, 0.3 * kL)) / kRad;
            worst = std::max(worst, std::abs(theta - expectedDegrees(x, shift)));
        }
    return worst;
}

TEST(Wetting, VertexFileIsInterpolatedOverTheTriangles) {
    std::string angles = "# x = -L vertices 30, x = +L vertices 90\n";
    for (int i = 0; i < 8; ++i) angles += (i & 1) ? "90\n" : "30  # x = -L\n";
    const std::string file = meshtest::writeText("wetting-plate.angles", angles);
    const SolidSet solids =
        movedSolids(plateScene("contact_angle: 60, contact_angle_vertices: " + file), 0, 0);
    const double worst = worstTopFaceError(solids);
    std::printf("vertex file: worst %.2e deg on the top face\n", worst);
    EXPECT_LT(worst, 1e-3);  // float storage of a linear field
}

TEST(Wetting, MeshRegionsHoldTheVerticesTheyCover) {
    // The x = −L vertices lie in the region (30°), the others take contact_angle (60°
    // here; 90° from a second region over x = +L): the same linear field on the face.
    const SolidSet solids = movedSolids(
        plateScene("contact_angle: 60, contact_angle_regions: [{box: {min: [-0.02, -0.02, -0.02], "
                   "max: [-0.005, 0.02, 0.02], contact_angle: 30}}, {sphere: {center: [0.01, 0, "
                   "0.01], radius: 0.03, contact_angle: 90}}]"),
        0, 0);
    EXPECT_LT(worstTopFaceError(solids), 1e-3);
}

TEST(Wetting, AnglesMoveWithTheMesh) {
    // Regions hold the rest points: after the mesh moved by L/2 along x the field has too.
    const SolidSet solids = movedSolids(
        plateScene("contact_angle: 90, contact_angle_regions: [{box: {min: [-0.02, -0.02, -0.02], "
                   "max: [-0.005, 0.02, 0.02], contact_angle: 30}}], "
                   "keyframes: [{time: 0}, {time: 1, translation: [0.005, 0, 0]}]"),
        0.5, 1.0);
    const double worst = worstTopFaceError(solids, /*shift=*/kL / 2);
    std::printf("moved by L/2: worst %.2e deg\n", worst);
    EXPECT_LT(worst, 1e-3);
}

TEST(Wetting, AnalyticRegionsReadAtTheNearestSurfacePoint) {
    const Scene scene = loadSceneFromString(R"(
domain: {min: [-0.01, -0.004, -0.01], max: [0.01, 0.004, 0.01], dx: 0.001}
colliders:
  - box: {min: [-0.02, -0.02, -0.02], max: [0.02, 0, 0.02], contact_angle: 90,
          contact_angle_regions: [{sphere: {center: [0, 0, 0], radius: 0.003, contact_angle: 30}}]}
)",
                                            "<wetting test>");
    const GridGeometry g(scene.domain.min, scene.domain.max, scene.domain.dx);
    const SolidSet solids(scene.colliders, g);
    // Beneath and above the wall inside the region's footprint, and outside it: the
    // surface point straight above or below is what counts, not the voxel itself (a
    // point 2.5 mm down beneath x = 2 mm is 3.2 mm from the centre, outside the ball).
    EXPECT_NEAR(solids.contactAngle({0.002, -0.0025, 0}) / kRad, 30, 1e-9);
    EXPECT_NEAR(solids.contactAngle({0.002, 0.0005, 0}) / kRad, 30, 1e-9);
    EXPECT_NEAR(solids.contactAngle({0.0035, -0.0005, 0}) / kRad, 90, 1e-9);
}

TEST(Wetting, MergedFileVerticesMapToOnePoint) {
    // Vertex 4 repeats vertex 0 (as STL files store corners): one point, both indices.
    const std::vector<meshtest::Vec3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
    const std::string p =
        meshtest::writeOff("wetting-merged.off", v, {{0, 2, 1}, {0, 1, 3}, {4, 3, 2}, {1, 2, 3}});
    const TriangleMesh m = loadTriangleMesh(p);
    ASSERT_EQ(m.points.size(), 4u);
    ASSERT_EQ(m.pointOfFileVertex.size(), 5u);
    EXPECT_EQ(m.pointOfFileVertex[4], m.pointOfFileVertex[0]);
    for (uint32_t i = 1; i < 4; ++i) EXPECT_EQ(m.points[m.pointOfFileVertex[i]], v[i]);
}

TEST(Wetting, BadVertexFilesAreNamedWithTheLine) {
    const std::string count = meshtest::writeText("wetting-count.angles", "30 30 30\n");
    std::string message = meshtest::errorOf([&] { readVertexContactAngles(count, 8); });
    EXPECT_NE(message.find(count), std::string::npos);
    EXPECT_NE(message.find("one contact angle per vertex of the mesh file (8), found 3"),
              std::string::npos);

    const std::string range = meshtest::writeText("wetting-range.angles", "30\n190\n");
    message = meshtest::errorOf([&] { readVertexContactAngles(range, 2); });
    EXPECT_NE(message.find(range + ":2"), std::string::npos);
    EXPECT_NE(message.find("[0, 180] deg, found 190 (vertex 1)"), std::string::npos);

    const std::string word = meshtest::writeText("wetting-word.angles", "30 wet\n");
    message = meshtest::errorOf([&] { readVertexContactAngles(word, 2); });
    EXPECT_NE(message.find(word + ":1"), std::string::npos);
    EXPECT_NE(message.find("'wet'"), std::string::npos);

    message = meshtest::errorOf([&] { readVertexContactAngles("/nonexistent/x.angles", 2); });
    EXPECT_NE(message.find("/nonexistent/x.angles"), std::string::npos);

    // Through the scene: the count is that of the mesh file (8 vertices).
    message = meshtest::errorOf([&] {
        movedSolids(plateScene("contact_angle: 60, contact_angle_vertices: " + count), 0, 0);
    });
    EXPECT_NE(message.find("colliders[0].mesh.contact_angle_vertices: " + count),
              std::string::npos);
    EXPECT_NE(message.find("(8), found 3"), std::string::npos);
}

}  // namespace
}  // namespace capillary
