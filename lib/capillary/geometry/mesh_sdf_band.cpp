// capillary/geometry/mesh_sdf_band.cpp — see mesh_sdf.h: MeshSdf::buildBand, the
// OpenVDB narrow band filled from the queries of mesh_sdf.cpp.
#include "capillary/core/error.h"
#include "capillary/geometry/mesh_sdf_impl.h"

#include <fmt/format.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tree/LeafManager.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

namespace capillary {

namespace {

using mesh_sdf_detail::Hint;
using openvdb::Vec3d;

// The per-point fields of buildBand: one finite value per mesh point.
void checkSurfaceFields(const TriangleMesh& mesh, const SurfaceFields* fields) {
    if (!fields) return;
    auto checkCount = [&](size_t n, const char* what) {
        CAPILLARY_REQUIRE(
            n == mesh.points.size(), mesh.source,
            fmt::format("buildBand: {} point {} for {} mesh points", n, what, mesh.points.size()));
    };
    if (const auto* pv = fields->pointVelocity) {
        checkCount(pv->size(), "velocities");
        for (size_t i = 0; i < pv->size(); ++i) {
            const Vec3d& v = (*pv)[i];
            CAPILLARY_REQUIRE(
                std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]), mesh.source,
                fmt::format("buildBand: point {} has a non-finite velocity ({}, {}, {})", i, v[0],
                            v[1], v[2]));
        }
    }
    if (const auto* pa = fields->pointContactAngle) {
        checkCount(pa->size(), "contact angles");
        for (size_t i = 0; i < pa->size(); ++i)
            CAPILLARY_REQUIRE(std::isfinite((*pa)[i]), mesh.source,
                              fmt::format("buildBand: point {} has a non-finite contact angle", i));
    }
}

// A per-point value at a closest point: the corners' values weighted by its barycentrics
// (linear over the triangle, as the points move).
template <typename T>
T atSurfacePoint(const TriangleMesh& mesh, const std::vector<T>& pointValue,
                 const ClosestPoint& c) {
    const auto& t = mesh.triangles[size_t(c.triangle)];
    const Vec3d& b = c.barycentric;
    return b[0] * pointValue[t[0]] + b[1] * pointValue[t[1]] + b[2] * pointValue[t[2]];
}

}  // namespace

openvdb::FloatGrid::Ptr MeshSdf::buildBand(const openvdb::math::Transform& transform,
                                           double halfWidthVoxels, const openvdb::MaskGrid* where,
                                           BandStats* stats, SurfaceFields* fields) const {
    const auto t0 = std::chrono::steady_clock::now();
    const Impl& m = *impl_;
    checkSurfaceFields(m.mesh, fields);
    const std::vector<Vec3d>* pointVelocity = fields ? fields->pointVelocity : nullptr;
    const std::vector<double>* pointAngle = fields ? fields->pointContactAngle : nullptr;
    CAPILLARY_REQUIRE(transform.isLinear() && transform.hasUniformScale(), m.mesh.source,
                      "the SDF grid needs a uniform linear transform");
    CAPILLARY_REQUIRE(halfWidthVoxels >= 1, m.mesh.source,
                      fmt::format("band half-width must be >= 1 voxel, got {}", halfWidthVoxels));
    const double dx = transform.voxelSize()[0];
    const double width = halfWidthVoxels * dx;
    const float background = float(width);
    using FloatTree = openvdb::FloatTree;
    using LeafT = FloatTree::LeafNodeType;

    // 1. The region to compute: `where` dilated, if given.
    openvdb::MaskTree::Ptr region;
    if (where) {
        CAPILLARY_REQUIRE(where->transform() == transform, m.mesh.source,
                          "the fluid-local mask must be on the SDF grid's transform");
        region = std::make_shared<openvdb::MaskTree>(where->tree());
        region->voxelizeActiveTiles();
        openvdb::tools::dilateActiveValues(*region, int(std::ceil(halfWidthVoxels)) + 1,
                                           openvdb::tools::NN_FACE_EDGE_VERTEX,
                                           openvdb::tools::EXPAND_TILES);
    }

    // 2. Candidate leaves: those touched by a triangle's index-space box grown by the
    // band (and, fluid-locally, holding part of the region).
    auto grid = openvdb::FloatGrid::create(background);
    grid->setTransform(transform.copy());
    grid->setGridClass(openvdb::GRID_LEVEL_SET);
    FloatTree& tree = grid->tree();
    {
        openvdb::MaskTree candidates;
        const int pad = int(std::ceil(halfWidthVoxels)) + 1;
        for (const auto& t : m.mesh.triangles) {
            Vec3d lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
            for (int k = 0; k < 3; ++k) {
                const Vec3d s = transform.worldToIndex(m.mesh.points[t[k]]);
                lo = openvdb::math::minComponent(lo, s);
                hi = openvdb::math::maxComponent(hi, s);
            }
            const openvdb::Coord a = openvdb::Coord::floor(lo).offsetBy(-pad);
            const openvdb::Coord b = openvdb::Coord::ceil(hi).offsetBy(pad);
            const openvdb::Coord a8(a[0] & ~7, a[1] & ~7, a[2] & ~7);
            for (int i = a8[0]; i <= b[0]; i += 8)
                for (int j = a8[1]; j <= b[1]; j += 8)
                    for (int k = a8[2]; k <= b[2]; k += 8)
                        candidates.touchLeaf(openvdb::Coord(i, j, k));
        }
        for (auto it = candidates.cbeginLeaf(); it; ++it) {
            const openvdb::Coord o = it->origin();
            if (region) {
                const auto* rl = region->probeConstLeaf(o);
                if (!(rl ? !rl->isEmpty() : region->isValueOn(o))) continue;
            }
            tree.touchLeaf(o);
        }
        // Fluid-locally, every leaf of the region is computed, also those no triangle is
        // near (one query each, by the leaf-skip below): their sign must come from the
        // mesh. Left to signedFloodFill, a partial band's far tiles would take the sign
        // of whatever leaf preceded them (a drop above head.off's crown can read as
        // inside the head, and seeding then drops most of its particles).
        if (region)
            for (auto it = region->cbeginLeaf(); it; ++it)
                if (!it->isEmpty()) tree.touchLeaf(it->origin());
    }

    // 3. Fill the leaves in parallel.
    std::atomic<int64_t> skipped{0}, queries{0}, rimCut{0}, windingSigns{0};
    const double halfDiagonal = 3.5 * std::sqrt(3.0) * dx;
    openvdb::tree::LeafManager<FloatTree> leaves(tree);
    // The surface fields: a leaf for each of φ's leaves that gets an active voxel, made
    // by the pass that fills it and added to the tree afterwards (one thread).
    using VelocityLeaf = openvdb::Vec3fTree::LeafNodeType;
    std::vector<std::unique_ptr<VelocityLeaf>> velocityLeaves(pointVelocity ? leaves.leafCount()
                                                                            : 0);
    std::vector<std::unique_ptr<LeafT>> angleLeaves(pointAngle ? leaves.leafCount() : 0);
    const float angleBackground = fields ? float(fields->contactAngleBackground) : 0.f;
    leaves.foreach ([&](LeafT& leaf, size_t leafIndex) {
        const openvdb::Coord o = leaf.origin();
        auto setFields = [&](openvdb::Index n, const ClosestPoint& c) {
            if (pointVelocity) {
                auto& vl = velocityLeaves[leafIndex];
                if (!vl) vl = std::make_unique<VelocityLeaf>(o, openvdb::Vec3f(0.0f), false);
                vl->setValueOn(n, openvdb::Vec3f(atSurfacePoint(m.mesh, *pointVelocity, c)));
            }
            if (pointAngle) {
                auto& al = angleLeaves[leafIndex];
                if (!al) al = std::make_unique<LeafT>(o, angleBackground, false);
                al->setValueOn(n, float(atSurfacePoint(m.mesh, *pointAngle, c)));
            }
        };
        const Impl::Query centre =
            m.query(transform.indexToWorld(o.asVec3d() + Vec3d(3.5)), nullptr);
        int64_t nq = 1, ncut = 0, nwinding = centre.signByWinding;
        if (centre.c.distance > width + halfDiagonal) {
            leaf.fill(centre.phi < 0 ? -background : background, false);
            skipped.fetch_add(1, std::memory_order_relaxed);
            queries.fetch_add(1, std::memory_order_relaxed);
            windingSigns.fetch_add(nwinding, std::memory_order_relaxed);
            return;
        }
        const openvdb::MaskTree::LeafNodeType* rl = region ? region->probeConstLeaf(o) : nullptr;
        const bool regionTile = region && !rl && region->isValueOn(o);
        Hint hint = centre.hint;
        const Vec3d centreWorld = transform.indexToWorld(o.asVec3d() + Vec3d(3.5));
        // φ is 1-Lipschitz: a voxel whose distance is bounded below by more than the band
        // (from the leaf centre's, or the previous voxel's along the z-row of 8) needs no
        // query; its sign is that of the voxel the bound came from.
        double rowBound = -1;
        float rowSign = 1;
        for (openvdb::Index n = 0; n < LeafT::SIZE; ++n) {
            if (region && !regionTile && !(rl && rl->isValueOn(n))) {
                leaf.setValueOff(n, centre.phi < 0 ? -background : background);
                continue;
            }
            const openvdb::Coord ijk = leaf.offsetToGlobalCoord(n);
            const Vec3d x = transform.indexToWorld(ijk);
            rowBound = (n & 7) == 0 ? -1 : rowBound - dx;
            if (rowBound > width) {
                leaf.setValueOff(n, rowSign * background);
                continue;
            }
            if (centre.c.distance - (x - centreWorld).length() > width) {
                leaf.setValueOff(n, centre.phi < 0 ? -background : background);
                continue;
            }
            const Impl::Query q = m.query(x, &hint);
            hint = q.hint;
            ++nq;
            nwinding += q.signByWinding;
            rowBound = q.c.distance;
            rowSign = q.phi < 0 ? -1.f : 1.f;
            const float phi = float(q.phi);
            if (std::abs(phi) >= background) {
                leaf.setValueOff(n, phi < 0 ? -background : background);
            } else if (q.c.onBorder && q.c.distance > dx) {
                ++ncut;
                leaf.setValueOff(n, phi < 0 ? -background : background);
            } else {
                leaf.setValueOn(n, phi);
                if (fields) setFields(n, q.c);
            }
        }
        queries.fetch_add(nq, std::memory_order_relaxed);
        rimCut.fetch_add(ncut, std::memory_order_relaxed);
        windingSigns.fetch_add(nwinding, std::memory_order_relaxed);
    });

    const int64_t candidateLeaves = int64_t(leaves.leafCount());

    // 4. Signs of the inactive values between the leaves, and tiles for empty leaves.
    openvdb::tools::signedFloodFill(tree);
    openvdb::tools::pruneLevelSet(tree);
    // The leaves with an active voxel are the ones pruneLevelSet kept in φ, so the field
    // grids have φ's topology.
    if (pointVelocity) {
        auto solidVelocity = openvdb::Vec3fGrid::create(openvdb::Vec3f(0.0f));
        solidVelocity->setTransform(transform.copy());
        solidVelocity->setVectorType(openvdb::VEC_CONTRAVARIANT_ABSOLUTE);
        for (auto& vl : velocityLeaves)
            if (vl) solidVelocity->tree().addLeaf(vl.release());
        fields->velocity = solidVelocity;
    }
    if (pointAngle) {
        auto angle = openvdb::FloatGrid::create(angleBackground);
        angle->setTransform(transform.copy());
        angle->setName("contact_angle");
        for (auto& al : angleLeaves)
            if (al) angle->tree().addLeaf(al.release());
        fields->contactAngle = angle;
    }

    if (stats) {
        stats->candidateLeaves = candidateLeaves;
        stats->skippedLeaves = skipped.load();
        stats->queries = queries.load();
        stats->rimCutVoxels = rimCut.load();
        stats->windingSigns = windingSigns.load();
        stats->activeVoxels = int64_t(tree.activeVoxelCount());
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return grid;
}

}  // namespace capillary
