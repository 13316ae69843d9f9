// Mesh SDF of an icosphere (icosahedron subdivided 4 times: 5120 faces, radius 5 cm,
// written to and read back from an OFF file) against the analytic distance |x − c| − R.
// Reference and tolerances (issue 4):
//   * over the band (3 voxels, dx = 1 mm): |φ − φ_exact| ≤ 0.05·dx + τ, with τ = R − min
//     over faces of the distance from c to the face — the tessellation error (the mesh lies
//     between the spheres of radius R − τ and R, so its distance differs by at most τ);
//   * sign right at every band voxel with |φ_exact| > τ (closer, the mesh and the sphere
//     may disagree legitimately);
//   * inactive values far inside are −background (signed flood fill);
//   * closestPoint: point = Σ barycentric·corners to 1e-12 m; the fluid-local band equals
//     the full band on its voxels, exactly, and holds only voxels near the given box.
#include "capillary/geometry/mesh_sdf.h"
#include "mesh_test_util.h"

using meshtest::Vec3d;

namespace {

struct Sphere {
    Vec3d c{0.0123, -0.0071, 0.0031};
    double r = 0.05;
    double tessellation = 0;
    std::unique_ptr<capillary::MeshSdf> sdf;
};

const Sphere& sphere() {
    static Sphere s = [] {
        Sphere s;
        std::vector<Vec3d> v;
        std::vector<meshtest::Tri> f;
        meshtest::icosphere(4, s.r, s.c, v, f);
        double minPlane = s.r;
        for (const auto& t : f) {
            const Vec3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).unitSafe();
            minPlane = std::min(minPlane, std::abs(n.dot(v[t[0]] - s.c)));
        }
        s.tessellation = s.r - minPlane;
        s.sdf = std::make_unique<capillary::MeshSdf>(
            capillary::loadTriangleMesh(meshtest::writeOff("icosphere.off", v, f)));
        return s;
    }();
    return s;
}

}  // namespace

TEST(MeshSdfSphere, BandMatchesAnalyticDistanceAndSign) {
    openvdb::initialize();
    const Sphere& s = sphere();
    ASSERT_EQ(s.sdf->mesh().triangles.size(), 5120u);
    EXPECT_TRUE(s.sdf->isClosed());
    const double dx = 1e-3;
    auto xform = openvdb::math::Transform::createLinearTransform(dx);
    capillary::BandStats st;
    auto grid = s.sdf->buildBand(*xform, 3.0, nullptr, &st);
    double maxErr = 0;
    int64_t wrongSign = 0, checkedSign = 0;
    for (auto it = grid->cbeginValueOn(); it; ++it) {
        const Vec3d x = xform->indexToWorld(it.getCoord());
        const double exact = (x - s.c).length() - s.r;
        maxErr = std::max(maxErr, std::abs(double(*it) - exact));
        if (std::abs(exact) > s.tessellation) {
            ++checkedSign;
            wrongSign += (*it < 0) != (exact < 0);
        }
    }
    const double tol = 0.05 * dx + s.tessellation;
    std::printf(
        "  icosphere: %lld active voxels, %lld queries, %.3f s; tessellation error %.3g m "
        "(%.3f dx); max |phi - exact| %.3g m (%.3f dx), tolerance %.3f dx; wrong signs %lld of "
        "%lld\n",
        (long long)st.activeVoxels, (long long)st.queries, st.seconds, s.tessellation,
        s.tessellation / dx, maxErr, maxErr / dx, tol / dx, (long long)wrongSign,
        (long long)checkedSign);
    EXPECT_LE(maxErr, tol);
    EXPECT_EQ(wrongSign, 0);
    // Every voxel within 2.9 dx of the sphere is in the band.
    const double expected = 4.0 / 3.0 * M_PI *
                            (std::pow(s.r + 2.9 * dx, 3) - std::pow(s.r - 2.9 * dx, 3)) /
                            (dx * dx * dx);
    EXPECT_GE(double(st.activeVoxels), 0.99 * expected);
    // Far inside and far outside (inactive) values carry the right sign.
    auto acc = grid->getConstAccessor();
    EXPECT_LT(acc.getValue(xform->worldToIndexCellCentered(s.c)), 0.f);
    EXPECT_GT(acc.getValue(xform->worldToIndexCellCentered(s.c + Vec3d(2 * s.r, 0, 0))), 0.f);
}

TEST(MeshSdfSphere, ClosestPointBarycentrics) {
    const Sphere& s = sphere();
    const auto& m = s.sdf->mesh();
    double maxDev = 0;
    for (int i = 0; i < 200; ++i) {
        const Vec3d x =
            s.c + (0.02 + 0.0004 * i) *
                      Vec3d(std::cos(0.7 * i), std::sin(1.3 * i), std::cos(0.37 * i)).unitSafe();
        const auto cp = s.sdf->closestPoint(x);
        const auto& t = m.triangles[cp.triangle];
        const Vec3d p = cp.barycentric[0] * m.points[t[0]] + cp.barycentric[1] * m.points[t[1]] +
                        cp.barycentric[2] * m.points[t[2]];
        maxDev = std::max(maxDev, (p - cp.point).length());
        EXPECT_NEAR(cp.barycentric[0] + cp.barycentric[1] + cp.barycentric[2], 1.0, 1e-12);
        EXPECT_NEAR(std::abs(s.sdf->signedDistance(x)), cp.distance, 1e-15);
        EXPECT_FALSE(cp.onBorder);
    }
    std::printf("  max |sum b_k corner_k - closest point| = %.3g m\n", maxDev);
    EXPECT_LE(maxDev, 1e-12);
}

TEST(MeshSdfSphere, FluidLocalBandIsTheFullBandNearTheFluid) {
    openvdb::initialize();
    const Sphere& s = sphere();
    const double dx = 1e-3;
    auto xform = openvdb::math::Transform::createLinearTransform(dx);
    auto full = s.sdf->buildBand(*xform, 3.0);
    // "Fluid": a 1 cm box at the sphere's +x pole.
    auto fluid = openvdb::MaskGrid::create();
    fluid->setTransform(xform->copy());
    const openvdb::Coord lo = xform->worldToIndexCellCentered(s.c + Vec3d(0.045, -0.005, -0.005));
    const openvdb::Coord hi = xform->worldToIndexCellCentered(s.c + Vec3d(0.055, 0.005, 0.005));
    fluid->tree().denseFill(openvdb::CoordBBox(lo, hi), true, true);
    capillary::BandStats st;
    auto local = s.sdf->buildBand(*xform, 3.0, fluid.get(), &st);
    auto facc = full->getConstAccessor();
    int64_t mismatched = 0, outside = 0;
    const openvdb::CoordBBox reach = openvdb::CoordBBox(lo, hi).expandBy(4);
    for (auto it = local->cbeginValueOn(); it; ++it) {
        mismatched += !facc.isValueOn(it.getCoord()) || facc.getValue(it.getCoord()) != *it;
        outside += !reach.isInside(it.getCoord());
    }
    std::printf("  fluid-local band: %lld active voxels (full band %lld), %lld queries, %.3f s\n",
                (long long)local->activeVoxelCount(), (long long)full->activeVoxelCount(),
                (long long)st.queries, st.seconds);
    EXPECT_EQ(mismatched, 0);
    EXPECT_EQ(outside, 0);
    EXPECT_GT(local->activeVoxelCount(), 100u);
    EXPECT_LT(local->activeVoxelCount() * 20, full->activeVoxelCount());
}
