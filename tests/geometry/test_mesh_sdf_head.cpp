// Mesh SDF of an open mesh: head.off (open at the neck), scaled 0.0135 to a 0.235 m
// head, dx = 1 mm, band 3 voxels.
// Reference and tolerances (issue 4):
//   * sign: at points 3 voxels in front of and behind the surface (off every 5th face
//     above the lowest 30% of the head) and on a lattice inside the skull, the sign of φ
//     equals an independent ray-parity inside test (majority of three nearly horizontal
//     rays, which cannot leave through the neck) — no mismatch allowed;
//   * the band has no sign jumps away from the neck rim: neighbouring active voxels with
//     opposite signs and |φa| + |φb| > 1.05·dx (a distance field changes by at most dx
//     between neighbours, so more is a jump, not a crossing) must have a voxel within one
//     voxel (dx, plus the 1.05 slack) of a border edge.
#include "capillary/geometry/mesh_sdf.h"
#include "mesh_test_util.h"

using meshtest::Vec3d;

namespace {

double segmentDistance(const Vec3d& x, const Vec3d& a, const Vec3d& b) {
    const Vec3d e = b - a;
    const double t = std::clamp((x - a).dot(e) / e.dot(e), 0.0, 1.0);
    return (x - (a + t * e)).length();
}

}  // namespace

TEST(MeshSdfHead, SignMatchesRayParityAndNoJumpsAwayFromTheRim) {
    openvdb::initialize();
    const double scale = 0.0135, dx = 1e-3;
    capillary::MeshSdf sdf(capillary::loadTriangleMesh(meshtest::meshPath("head.off"), scale));
    const auto& m = sdf.mesh();
    EXPECT_FALSE(sdf.isClosed());
    const auto box = m.bounds();
    const double height = box.extents()[1];
    std::printf("  head: %zu triangles, %lld border edges, %.3f m tall\n", m.triangles.size(),
                (long long)sdf.borderEdges(), height);

    // 1. Sign against ray parity.
    // Majority of three nearly horizontal rays (a ray grazing an edge or leaving through a
    // small hole can miscount; three rarely all do).
    const Vec3d dirs[3] = {Vec3d(1.0, 0.0123, 0.0371).unitSafe(),
                           Vec3d(-0.0217, 0.0153, 1.0).unitSafe(),
                           Vec3d(-1.0, -0.0131, 0.0291).unitSafe()};
    auto insideRef = [&](const Vec3d& x) {
        int votes = 0;
        for (const auto& d : dirs) votes += meshtest::insideByParity(x, d, m.points, m.triangles);
        return votes >= 2;
    };
    int64_t checked = 0, wrong = 0;
    auto check = [&](const Vec3d& x) {
        const bool inside = insideRef(x);
        const double phi = sdf.signedDistance(x);
        ++checked;
        if ((phi < 0) != inside) {
            ++wrong;
            if (wrong < 5)
                std::printf("  mismatch at (%g %g %g): phi %g, parity inside %d\n", x[0], x[1],
                            x[2], phi, inside);
        }
    };
    for (size_t f = 0; f < m.triangles.size(); f += 5) {
        const auto& t = m.triangles[f];
        const Vec3d c = (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3.0;
        if (c[1] < box.min()[1] + 0.3 * height) continue;
        const Vec3d n =
            (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).unitSafe();
        check(c + 3 * dx * n);
        check(c - 3 * dx * n);
    }
    int64_t insideLattice = 0;
    for (double fx = 0.3; fx <= 0.71; fx += 0.1)
        for (double fy = 0.4; fy <= 0.81; fy += 0.1)
            for (double fz = 0.3; fz <= 0.71; fz += 0.1) {
                const Vec3d x = box.min() + Vec3d(fx, fy, fz) * box.extents();
                insideLattice += insideRef(x);
                check(x);
            }
    std::printf(
        "  sign vs ray parity: %lld points (%lld lattice points inside the skull), %lld wrong\n",
        (long long)checked, (long long)insideLattice, (long long)wrong);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(insideLattice, 20);

    // 2. Sign jumps in the band, and their distance to the rim.
    auto xform = openvdb::math::Transform::createLinearTransform(dx);
    capillary::BandStats st;
    auto grid = sdf.buildBand(*xform, 3.0, nullptr, &st);
    std::vector<std::pair<Vec3d, Vec3d>> border;
    {
        std::map<std::pair<uint32_t, uint32_t>, int> count;
        for (const auto& t : m.triangles)
            for (int k = 0; k < 3; ++k)
                ++count[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
        for (const auto& [e, n] : count)
            if (n == 1) border.push_back({m.points[e.first], m.points[e.second]});
    }
    auto rimDistance = [&](const Vec3d& x) {
        double d = 1e300;
        for (const auto& [a, b] : border) d = std::min(d, segmentDistance(x, a, b));
        return d;
    };
    auto acc = grid->getConstAccessor();
    int64_t jumps = 0, farJumps = 0;
    double worst = 0;
    for (auto it = grid->cbeginValueOn(); it; ++it)
        for (int a = 0; a < 3; ++a) {
            openvdb::Coord nb = it.getCoord();
            nb[a] += 1;
            float other;
            if (!acc.probeValue(nb, other)) continue;
            if ((*it < 0) == (other < 0) || std::abs(*it) + std::abs(other) <= 1.05 * dx) continue;
            ++jumps;
            const double d = std::min(rimDistance(xform->indexToWorld(it.getCoord())),
                                      rimDistance(xform->indexToWorld(nb)));
            worst = std::max(worst, d);
            farJumps += d > 1.05 * dx;
        }
    std::printf(
        "  band: %lld active voxels, %lld rim voxels cut, %.3f s; %lld sign jumps, "
        "the farthest %.2f dx from the rim, %lld beyond one voxel\n",
        (long long)st.activeVoxels, (long long)st.rimCutVoxels, st.seconds, (long long)jumps,
        worst / dx, (long long)farJumps);
    EXPECT_EQ(farJumps, 0);
}

// A fluid-local band around a drop above the crown (the crown at y = 17.36·scale =
// 239.6 mm): the region (the drop's box dilated as the simulation does) reaches the
// crown, so a few leaves near the mesh are computed and the rest of the region lies
// beyond the band. Every voxel 5 mm or more above the crown must read outside (φ > 0).
// Before every region leaf was computed, signedFloodFill gave those far tiles the sign
// of a neighbouring leaf, and the drop read as inside the head (seeding kept 438 of its
// 2 584 particles).
TEST(MeshSdfHead, FluidLocalRegionFarFromTheMeshHasTheOutsideSign) {
    const double scale = 0.0138, dx = 1e-3;
    capillary::MeshSdf sdf(capillary::loadTriangleMesh(meshtest::meshPath("head.off"), scale));
    auto xform = openvdb::math::Transform::createLinearTransform(dx);
    auto where = openvdb::MaskGrid::create(false);
    where->setTransform(xform);
    where->tree().denseFill(openvdb::CoordBBox({-9, 243, -9}, {9, 261, 9}), true, false);
    auto phi = sdf.buildBand(*xform, 3.0, where.get());
    auto acc = phi->getConstAccessor();
    int64_t inside = 0, total = 0;
    for (auto it = where->cbeginValueOn(); it; ++it) {
        if (it.getCoord()[1] < 245) continue;
        ++total;
        inside += acc.getValue(it.getCoord()) <= 0;
    }
    std::printf("%lld voxels 5-21 mm above the crown: %lld read inside\n", (long long)total,
                (long long)inside);
    EXPECT_EQ(inside, 0);
}
