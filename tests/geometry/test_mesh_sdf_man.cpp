// Mesh SDF of a closed mesh, man.off scaled 1.8 (a 1.8 m body), dx = 4 mm, band 3,
// against OpenVDB's tools::meshToVolume on the same transform and band.
// Reference and tolerance (issue 4): on the voxels active in both bands with
// |φ_vdb| < 2.5·dx (meshToVolume's band edge is not exact), |φ − φ_vdb| ≤ 0.1·dx and the
// signs agree — the issue asks for all of them. Where they do not, an independent
// reference says which one is right, and it must be ours at every voxel:
//   * magnitudes: the exact distance, brute force over all 34 986 triangles with
//     OpenVDB's own point–triangle routine (measured 2026-12-17, meshToVolume without its
//     renormalisation, see below: 0.16% of the compared voxels differ by more than
//     0.1·dx, up to 0.55 dx; ours is exact at all, to 1e-7 dx, meshToVolume's at none);
//   * signs: man.off intersects itself (CGAL's PMP::does_self_intersect says so), so the
//     reference is the generalised winding number (> ½ inside, which has an answer in
//     overlaps), brute force over all triangles (measured: 0.98% opposite signs, 0.45%
//     with meshToVolume's default flags; the winding number with ours at all of them).
//     Before the SDF took the winding number's sign where the closest triangle's sides
//     are not clean (mesh_sdf.h), the pseudo-normal alone was wrong at 0.27% of the band.
// Also: our sign is the winding number's at a sample of every 300th compared voxel, and
// off the band the inactive values have the sign of a ray-parity test (no tolerance).
#include "capillary/geometry/mesh_sdf.h"
#include "mesh_test_util.h"

#include <openvdb/math/Proximity.h>
#include <openvdb/tools/MeshToVolume.h>

#include <limits>

using meshtest::Vec3d;

TEST(MeshSdfMan, AgreesWithOpenVdbMeshToVolume) {
    openvdb::initialize();
    const double dx = 4e-3;
    capillary::MeshSdf sdf(capillary::loadTriangleMesh(meshtest::meshPath("man.off"), 1.8));
    const auto& m = sdf.mesh();
    EXPECT_TRUE(sdf.isClosed());
    auto xform = openvdb::math::Transform::createLinearTransform(dx);
    capillary::BandStats st;
    auto ours = sdf.buildBand(*xform, 3.0, nullptr, &st);

    std::vector<openvdb::Vec3s> pts;
    std::vector<openvdb::Vec3I> tris;
    for (const auto& p : m.points) pts.push_back(xform->worldToIndex(p));
    for (const auto& t : m.triangles) tris.emplace_back(t[0], t[1], t[2]);
    // Without its two clean-up steps, which alter the distances near self-intersections
    // on purpose ("smooths out bumps caused by self intersecting or overlapping portions
    // of the mesh"): with them, 1.5% of the compared voxels differ by more than 0.1 dx
    // (up to 2.4 dx, ours exact at all of them); without, 0.16% (up to 0.55 dx).
    const int flags = openvdb::tools::DISABLE_INTERSECTING_VOXEL_REMOVAL |
                      openvdb::tools::DISABLE_RENORMALIZATION;
    auto ref = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
        openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec3I>(pts, tris),
        *xform, 3.0f, 3.0f, flags);

    // Where the two signs differ, a ray-parity test says which one is right: man.off
    // intersects itself (CGAL finds it), and inside an overlap the signs may differ.
    const Vec3d dir = Vec3d(0.0123, 1.0, 0.0371).unitSafe();
    auto racc = ref->getConstAccessor();
    int64_t both = 0, signs = 0, oursRight = 0, refRight = 0, beyond = 0;
    double maxDiff = 0;
    // The exact distance (brute force over every triangle, OpenVDB's point–triangle
    // routine, not the AABB tree ours uses) where the two differ by more than 0.1 dx.
    auto exactDistance = [&](const Vec3d& x) {
        double best = std::numeric_limits<double>::max();
        for (const auto& t : m.triangles) {
            openvdb::Vec3d uvw;
            const Vec3d c = openvdb::math::closestPointOnTriangleToPoint(
                m.points[t[0]], m.points[t[1]], m.points[t[2]], x, uvw);
            best = std::min(best, (c - x).lengthSqr());
        }
        return std::sqrt(best);
    };
    // The generalised winding number (Jacobson et al. 2013; Van Oosterom–Strackee solid
    // angles): 1 inside a closed surface, 2 where two parts of it overlap, 0 outside — the
    // inside test that has an answer where the mesh intersects itself (parity does not).
    auto windingNumber = [&](const Vec3d& x) {
        double omega = 0;
        for (const auto& t : m.triangles) {
            const Vec3d a = m.points[t[0]] - x, b = m.points[t[1]] - x, c = m.points[t[2]] - x;
            const double la = a.length(), lb = b.length(), lc = c.length();
            const double num = a.dot(b.cross(c));
            const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
            omega += 2 * std::atan2(num, den);
        }
        return omega / (4 * M_PI);
    };
    int64_t oursWinding = 0, refWinding = 0, sampled = 0, sampledWrong = 0;
    int64_t oursExact = 0, refExact = 0;
    double oursWorst = 0;
    for (auto it = ours->cbeginValueOn(); it; ++it) {
        float r;
        if (!racc.probeValue(it.getCoord(), r) || std::abs(r) >= 2.5 * dx) continue;
        ++both;
        if (both % 300 == 0) {
            ++sampled;
            sampledWrong += (*it < 0) != (windingNumber(xform->indexToWorld(it.getCoord())) > 0.5);
        }
        if ((*it < 0) != (r < 0) && std::abs(r) > 1e-6 * dx) {
            ++signs;
            const bool inside = meshtest::insideByParity(xform->indexToWorld(it.getCoord()), dir,
                                                         m.points, m.triangles);
            oursRight += (*it < 0) == inside;
            refRight += (r < 0) == inside;
            const bool wound = windingNumber(xform->indexToWorld(it.getCoord())) > 0.5;
            oursWinding += (*it < 0) == wound;
            refWinding += (r < 0) == wound;
            continue;
        }
        maxDiff = std::max(maxDiff, double(std::abs(*it - r)));
        if (std::abs(*it - r) <= 0.1 * dx) continue;
        ++beyond;
        const double exact = exactDistance(xform->indexToWorld(it.getCoord()));
        const double oursError = std::abs(std::abs(double(*it)) - exact);
        oursWorst = std::max(oursWorst, oursError);
        oursExact += oursError <= 1e-3 * dx;
        refExact += std::abs(std::abs(double(r)) - exact) <= 1e-3 * dx;
    }
    std::printf(
        "  where the two differ by more than 0.1 dx (%lld voxels), the brute-force distance "
        "equals ours at %lld (worst %.2e dx) and meshToVolume's at %lld\n",
        (long long)beyond, (long long)oursExact, oursWorst / dx, (long long)refExact);
    std::printf(
        "  where the signs differ (%lld voxels), the winding number (> 1/2 inside) sides with "
        "ours at %lld and with meshToVolume at %lld\n",
        (long long)signs, (long long)oursWinding, (long long)refWinding);
    std::printf(
        "  sample of %lld compared voxels: %lld signs differ from the winding number's; %lld "
        "queries "
        "of the band signed by the winding number\n",
        (long long)sampled, (long long)sampledWrong, (long long)st.windingSigns);
    std::printf(
        "  man: %zu triangles; ours %lld active voxels in %.3f s (%lld queries); meshToVolume "
        "%lld; "
        "compared %lld, max |diff| where the signs agree %.4f dx, %lld voxels beyond 0.1 dx; sign "
        "disagreements %lld (ray parity sides with ours at %lld, with meshToVolume at %lld)\n",
        m.triangles.size(), (long long)st.activeVoxels, st.seconds, (long long)st.queries,
        (long long)ref->activeVoxelCount(), (long long)both, maxDiff / dx, (long long)beyond,
        (long long)signs, (long long)oursRight, (long long)refRight);
    EXPECT_GT(both, int64_t(0.9 * double(ref->activeVoxelCount()) * 5.0 / 6.0));
    // See the header. Measured 2026-12-17: 942 voxels (0.16%) beyond 0.1 dx, all exact
    // in ours; 5942 (0.98%) opposite signs, all ours by the winding number.
    EXPECT_EQ(oursExact, beyond);  // every magnitude difference is meshToVolume's
    EXPECT_LT(oursWorst, 1e-3 * dx);
    EXPECT_EQ(oursWinding, signs);  // every sign difference is meshToVolume's
    EXPECT_GT(sampled, 1000);
    EXPECT_EQ(sampledWrong, 0);
    EXPECT_GT(st.windingSigns, 0);

    // Deep inside and far outside (inactive values, flood-filled): the sign of a ray-parity
    // inside test, on a lattice over the bounding box.
    const auto box = m.bounds();
    auto acc = ours->getConstAccessor();
    int64_t deepInside = 0, wrongFar = 0, far = 0;
    for (double fx = 0.1; fx < 0.95; fx += 0.2)
        for (double fy = 0.1; fy < 0.95; fy += 0.2)
            for (double fz = 0.05; fz < 0.99; fz += 0.1) {
                const Vec3d x = box.min() + Vec3d(fx, fy, fz) * box.extents();
                const openvdb::Coord ijk = xform->worldToIndexCellCentered(x);
                if (acc.isValueOn(ijk)) continue;
                const bool inside =
                    meshtest::insideByParity(xform->indexToWorld(ijk), dir, m.points, m.triangles);
                ++far;
                deepInside += inside;
                wrongFar += (acc.getValue(ijk) < 0) != inside;
            }
    std::printf("  off-band lattice: %lld points (%lld inside), %lld wrong signs\n", (long long)far,
                (long long)deepInside, (long long)wrongFar);
    EXPECT_GT(deepInside, 0);
    EXPECT_EQ(wrongFar, 0);
}
