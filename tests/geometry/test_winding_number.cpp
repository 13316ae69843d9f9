// The generalised winding number, and the mesh SDF's sign on a closed mesh that
// intersects itself.
// References and tolerances:
//   * an icosphere (1280 faces): the exact solid-angle sum is 1 inside and 0 outside to
//     1e-9 (a closed surface gives integers); the hierarchy (β = 2) is within 0.06 of
//     the exact sum at every point, near the surface too (measured 0.032; it needs to
//     be within ½ to tell inside from outside);
//   * two overlapping icospheres in one mesh (each closed, together self-intersecting):
//     2 in the lens both enclose, 1 in one only, 0 outside, to the same tolerances;
//   * the SDF of those two spheres: at every band voxel farther than the tessellation
//     error from both spheres, the sign is that of the union (inside either sphere), no
//     exception. The same mesh marked as not self-intersecting (the pseudo-normal
//     alone) gets the lens's voxels wrong — the case the winding number is for;
//   * a mesh sequence whose second frame intersects itself (the first does not) signs
//     every pose by the winding number.
#include "capillary/geometry/collider_motion.h"
#include "capillary/geometry/mesh_sdf.h"
#include "capillary/geometry/winding_number.h"
#include "mesh_test_util.h"

using meshtest::Vec3d;

namespace {

struct TwoSpheres {
    Vec3d c1{0.0, 0.0, 0.0}, c2{0.03, 0.004, -0.002};
    double r1 = 0.025, r2 = 0.02;
    double tessellation = 0;  // the largest R − (distance from centre to a face plane)
    std::vector<Vec3d> v;
    std::vector<meshtest::Tri> f;

    TwoSpheres() {
        std::vector<Vec3d> v2;
        std::vector<meshtest::Tri> f2;
        meshtest::icosphere(3, r1, c1, v, f);
        meshtest::icosphere(3, r2, c2, v2, f2);
        const uint32_t n = uint32_t(v.size());
        v.insert(v.end(), v2.begin(), v2.end());
        for (auto t : f2) f.push_back({t[0] + n, t[1] + n, t[2] + n});
        for (const auto& t : f) {
            const Vec3d nrm = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).unitSafe();
            const bool first = t[0] < n;
            const double plane = std::abs(nrm.dot(v[t[0]] - (first ? c1 : c2)));
            tessellation = std::max(tessellation, (first ? r1 : r2) - plane);
        }
    }
    // Inside either sphere: 1 or 2 enclosing spheres.
    int enclosing(const Vec3d& x) const {
        return ((x - c1).length() < r1) + ((x - c2).length() < r2);
    }
    // Distance from x to the nearer sphere surface.
    double nearestSurface(const Vec3d& x) const {
        return std::min(std::abs((x - c1).length() - r1), std::abs((x - c2).length() - r2));
    }
};

}  // namespace

TEST(WindingNumber, IcosphereIsOneInsideZeroOutside) {
    std::vector<Vec3d> v;
    std::vector<meshtest::Tri> f;
    const Vec3d c(0.01, -0.02, 0.005);
    const double r = 0.05;
    meshtest::icosphere(3, r, c, v, f);
    capillary::WindingNumber w(v, f);
    double worstExact = 0, worstFast = 0;
    int n = 0;
    for (int i = 0; i < 2000; ++i) {
        // Radii from 0.1 r to 2 r, more of them near the surface.
        const double s = i % 2 ? 0.1 + 1.9 * (i % 97) / 96.0 : 0.9 + 0.2 * (i % 89) / 88.0;
        const Vec3d x =
            c +
            s * r * Vec3d(std::cos(0.7 * i), std::sin(1.3 * i), std::cos(0.37 * i + 1)).unitSafe();
        if (std::abs((x - c).length() - r) < 0.02 * r) continue;  // the faces lie within 0.6% of r
        const double expected = (x - c).length() < r ? 1.0 : 0.0;
        const double exact = w.exactAt(x), fast = w.at(x);
        worstExact = std::max(worstExact, std::abs(exact - expected));
        worstFast = std::max(worstFast, std::abs(fast - exact));
        ++n;
    }
    std::printf("  icosphere, %d points: |exact - 0 or 1| <= %.2e, |hierarchy - exact| <= %.2e\n",
                n, worstExact, worstFast);
    EXPECT_GT(n, 1500);
    EXPECT_LT(worstExact, 1e-9);
    EXPECT_LT(worstFast, 0.06);
    // On a face, without it: halfway between its sides.
    EXPECT_NEAR(w.at((v[f[7][0]] + v[f[7][1]] + v[f[7][2]]) / 3.0, 7), 0.5, 0.06);
}

TEST(WindingNumber, OverlappingSpheresCountTwoInTheLens) {
    const TwoSpheres s;
    capillary::WindingNumber w(s.v, s.f);
    double worstExact = 0, worstFast = 0;
    int lens = 0;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 20; ++j) {
            const Vec3d x(-0.03 + 0.08 * i / 39.0, -0.03 + 0.06 * j / 19.0, 0.001);
            if (s.nearestSurface(x) < 2 * s.tessellation) continue;
            const int expected = s.enclosing(x);
            const double exact = w.exactAt(x), fast = w.at(x);
            worstExact = std::max(worstExact, std::abs(exact - expected));
            worstFast = std::max(worstFast, std::abs(fast - exact));
            lens += expected == 2;
        }
    std::printf(
        "  two spheres: %d lens points; |exact - count| <= %.2e, |hierarchy - exact| <= %.2e\n",
        lens, worstExact, worstFast);
    EXPECT_GT(lens, 20);
    EXPECT_LT(worstExact, 1e-9);
    EXPECT_LT(worstFast, 0.06);
}

namespace {
// Band voxels of `sdf` farther than 2 tessellation errors from both spheres whose sign is
// not the union's; `checked` counts the voxels compared, `lens` those in both spheres.
int64_t wrongUnionSigns(const TwoSpheres& s, const capillary::MeshSdf& sdf, double dx,
                        int64_t* checked, int64_t* lens, capillary::BandStats* st) {
    auto xform = openvdb::math::Transform::createLinearTransform(dx);
    auto grid = sdf.buildBand(*xform, 3.0, nullptr, st);
    int64_t wrong = 0;
    *checked = *lens = 0;
    for (auto it = grid->cbeginValueOn(); it; ++it) {
        const Vec3d x = xform->indexToWorld(it.getCoord());
        if (s.nearestSurface(x) < 2 * s.tessellation) continue;
        ++*checked;
        *lens += s.enclosing(x) == 2;
        wrong += (*it < 0) != (s.enclosing(x) > 0);
    }
    return wrong;
}
}  // namespace

TEST(MeshSdfSelfIntersecting, OverlappingSpheresTakeTheUnionsSign) {
    openvdb::initialize();
    const TwoSpheres s;
    const double dx = 1e-3;
    auto mesh = capillary::loadTriangleMesh(meshtest::writeOff("two-spheres.off", s.v, s.f));
    ASSERT_EQ(mesh.selfIntersectionCheck, 1);  // CGAL sees the two spheres cross
    capillary::TriangleMesh unmarked = mesh;
    unmarked.selfIntersectionCheck = 0;

    capillary::MeshSdf sdf(std::move(mesh));
    ASSERT_TRUE(sdf.signsByWindingNumber());
    int64_t checked = 0, lens = 0;
    capillary::BandStats st;
    const int64_t wrong = wrongUnionSigns(s, sdf, dx, &checked, &lens, &st);

    capillary::MeshSdf pseudoNormalOnly(std::move(unmarked));
    ASSERT_FALSE(pseudoNormalOnly.signsByWindingNumber());
    int64_t checked0 = 0, lens0 = 0;
    capillary::BandStats st0;
    const int64_t wrong0 = wrongUnionSigns(s, pseudoNormalOnly, dx, &checked0, &lens0, &st0);
    std::printf(
        "  two spheres, dx 1 mm: %lld band voxels compared (%lld in the lens); wrong signs %lld "
        "with the "
        "winding number (%lld of %lld queries signed by it, %.3f s), %lld with the pseudo-normal "
        "alone "
        "(%.3f s)\n",
        (long long)checked, (long long)lens, (long long)wrong, (long long)st.windingSigns,
        (long long)st.queries, st.seconds, (long long)wrong0, st0.seconds);
    EXPECT_GT(lens, 100);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(wrong0, 100);  // the pseudo-normal of the inner surface says "outside" in the lens
    EXPECT_EQ(checked0, checked);
    // Most queries keep the pseudo-normal: only those near the lens need the winding number.
    EXPECT_LT(st.windingSigns * 2, st.queries);
}

TEST(MeshSdfSelfIntersecting, ASequenceWithOneIntersectingFrameIsSignedByTheWindingNumber) {
    openvdb::initialize();
    TwoSpheres s;
    const uint32_t n = uint32_t(s.v.size() / 2);
    std::vector<Vec3d> apart = s.v;
    for (uint32_t i = n; i < apart.size(); ++i)
        apart[i] += Vec3d(0.03, 0, 0);  // 6 cm apart: no overlap
    const std::string pattern =
        meshtest::writeSequence("two-spheres.%02d.off", 0, {apart, s.v}, s.f);
    EXPECT_EQ(capillary::loadTriangleMesh(meshtest::frameName(pattern, 0)).selfIntersectionCheck,
              0);
    capillary::MeshSource source;
    source.file = pattern;
    source.isSequence = true;
    source.sequence = {0, 1, 24.0};
    const capillary::ColliderMotion motion(source, "colliders[0]");
    EXPECT_EQ(motion.meshAt(0.0).selfIntersectionCheck, 1);
    const capillary::MeshSdf sdf(motion.meshAt(1.0 / 24));
    EXPECT_TRUE(sdf.signsByWindingNumber());
    // In the lens of the second frame: inside.
    const Vec3d lens = 0.5 * (s.c1 + Vec3d(s.r1, 0, 0) + s.c2 - Vec3d(s.r2, 0, 0));
    ASSERT_EQ(s.enclosing(lens), 2);
    EXPECT_LT(sdf.signedDistance(lens), 0.0);
}
