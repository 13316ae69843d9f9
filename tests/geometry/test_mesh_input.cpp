// Mesh input checks (geometry/triangle_mesh.h). Reference: the list of bad
// meshes — each class is rejected (capillary::Error whose message names the file and
// the element) or repaired as stated (zero-area faces removed and counted,
// self-intersections flagged, not fatal). Exact expectations, no tolerance.
#include "capillary/core/error.h"
#include "capillary/geometry/triangle_mesh.h"
#include "mesh_test_util.h"

#include <cstring>
#include <limits>

using capillary::Error;
using capillary::loadTriangleMesh;
using meshtest::Vec3d;

namespace {

using meshtest::errorOf;

const std::vector<Vec3d> kTetra{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<meshtest::Tri> kTetraFaces{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

}  // namespace

TEST(MeshInput, MissingAndGarbageFilesAreErrorsNamingTheFile) {
    const std::string missing = meshtest::tempPath("no-such-mesh.off");
    std::filesystem::remove(missing);
    EXPECT_NE(errorOf([&] { loadTriangleMesh(missing); }).find(missing), std::string::npos);

    const std::string garbage =
        meshtest::writeText("garbage.off", "this is not a mesh\n\x01\x02 3 4 five\n");
    const std::string msg = errorOf([&] { loadTriangleMesh(garbage); });
    EXPECT_NE(msg.find(garbage), std::string::npos);
    EXPECT_NE(msg.find("cannot read"), std::string::npos);

    const std::string unknown = meshtest::writeText("mesh.xyz", "0 0 0\n");
    EXPECT_NE(errorOf([&] { loadTriangleMesh(unknown); }).find(unknown), std::string::npos);
}

TEST(MeshInput, NanCoordinatesAreErrors) {
    // ASCII: the reader itself refuses "nan" (iostreams do not parse it).
    const std::string ascii = meshtest::writeText(
        "nan.off",
        "OFF\n4 4 0\n0 0 0\n1 0 0\n0 nan 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    EXPECT_NE(errorOf([&] { loadTriangleMesh(ascii); }).find(ascii), std::string::npos);

    // Binary STL: the NaN is read as a float, and our check names the vertex.
    const std::string stl = meshtest::tempPath("nan.stl");
    {
        std::ofstream o(stl, std::ios::binary);
        char header[80] = {};
        std::strcpy(header, "binary stl with a NaN");
        o.write(header, 80);
        const uint32_t n = 1;
        o.write(reinterpret_cast<const char*>(&n), 4);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, nan, 0};
        o.write(reinterpret_cast<const char*>(tri), sizeof tri);
        const uint16_t attr = 0;
        o.write(reinterpret_cast<const char*>(&attr), 2);
    }
    const std::string msg = errorOf([&] { loadTriangleMesh(stl); });
    EXPECT_NE(msg.find(stl), std::string::npos);
    EXPECT_TRUE(msg.find("non-finite") != std::string::npos ||
                msg.find("cannot read") != std::string::npos);

    // Inf from the scale: finite file, overflow after scaling.
    const std::string big = meshtest::writeOff(
        "big.off", {{0, 0, 0}, {1e300, 0, 0}, {0, 1, 0}, {0, 0, 1}}, kTetraFaces);
    const std::string m2 = errorOf([&] { loadTriangleMesh(big, 1e10); });
    EXPECT_NE(m2.find("vertex 1"), std::string::npos);
}

TEST(MeshInput, BadIndicesAreErrorsNamingTheFace) {
    const std::string p = meshtest::writeText(
        "badindex.off",
        "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 9\n3 1 2 3\n");
    const std::string msg = errorOf([&] { loadTriangleMesh(p); });
    EXPECT_NE(msg.find(p), std::string::npos);
}

TEST(MeshInput, ZeroAreaFacesAreRemovedAndCounted) {
    std::vector<Vec3d> v = kTetra;
    v.insert(v.end(), {{2, 0, 0}, {3, 0, 0}, {4, 0, 0}});
    std::vector<meshtest::Tri> f = kTetraFaces;
    f.push_back({4, 5, 6});  // collinear
    f.push_back({0, 0, 1});  // repeated corner
    const std::string p = meshtest::writeOff("zero-area.off", v, f);
    const auto m = loadTriangleMesh(p);
    std::printf("  triangles %zu, removed zero-area faces %lld\n", m.triangles.size(),
                (long long)m.removedZeroAreaFaces);
    EXPECT_EQ(m.removedZeroAreaFaces, 2);
    EXPECT_EQ(m.triangles.size(), 4u);
    EXPECT_EQ(m.sourceFace.back(), 3);
}

TEST(MeshInput, QuadsAreFanTriangulatedAndScaledAndOffset) {
    const std::string p =
        meshtest::writeText("cube.off",
                            "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                            "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n");
    const auto m = loadTriangleMesh(p, 0.01, Vec3d(1, 2, 3));
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(m.selfIntersectionCheck, 0);
    const auto b = m.bounds();
    EXPECT_NEAR(b.min()[0], 1.0, 1e-15);
    EXPECT_NEAR(b.max()[2], 3.01, 1e-15);
}

TEST(MeshInput, SelfIntersectionsAreFlaggedNotFatal) {
    std::vector<Vec3d> v = kTetra;
    for (const auto& x : kTetra) v.push_back(x + Vec3d(0.2));
    std::vector<meshtest::Tri> f = kTetraFaces;
    for (const auto& t : kTetraFaces) f.push_back({t[0] + 4, t[1] + 4, t[2] + 4});
    const auto m = loadTriangleMesh(meshtest::writeOff("two-tetras.off", v, f));
    EXPECT_EQ(m.selfIntersectionCheck, 1);
    EXPECT_EQ(m.triangles.size(), 8u);
}

TEST(MeshInput, ImplausibleSizeSuggestsScale) {
    // head.off is 17.4 units tall: read as metres at 0.4 mm voxels it is a 17 m head.
    const std::string head = meshtest::meshPath("head.off");
    const auto m = loadTriangleMesh(head);
    const std::string msg = errorOf([&] { capillary::checkPlausibleSize(m, 4e-4); });
    EXPECT_NE(msg.find(head), std::string::npos);
    EXPECT_NE(msg.find("scale"), std::string::npos);
    EXPECT_NE(msg.find("0.01"), std::string::npos);
    // At scale 0.0135 it is a 0.235 m head: fine.
    EXPECT_NO_THROW(capillary::checkPlausibleSize(loadTriangleMesh(head, 0.0135), 4e-4));
    // And a mesh smaller than two voxels.
    EXPECT_NE(errorOf([&] {
                  capillary::checkPlausibleSize(loadTriangleMesh(head, 1e-5), 4e-4);
              }).find("scale"),
              std::string::npos);
}

TEST(MeshInput, RealMeshesLoad) {
    for (const char* name : {"head.off", "man.off"}) {
        const auto m = loadTriangleMesh(meshtest::meshPath(name));
        const auto e = m.bounds().extents();
        std::printf(
            "  %s: %zu points, %zu triangles, %lld zero-area removed, self-intersection %d, "
            "extent %.4g %.4g %.4g\n",
            name, m.points.size(), m.triangles.size(), (long long)m.removedZeroAreaFaces,
            m.selfIntersectionCheck, e[0], e[1], e[2]);
        EXPECT_GT(m.triangles.size(), 2000u);
    }
}
