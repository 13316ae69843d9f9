// capillary/geometry/mesh_sdf.cpp — see mesh_sdf.h.
#include "capillary/geometry/mesh_sdf.h"

#include "capillary/core/error.h"
#include "capillary/geometry/winding_number.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <fmt/format.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <unordered_map>

namespace capillary {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Hint = Tree::Point_and_primitive_id;
using openvdb::Vec3d;

constexpr double kFeatureEps = 1e-7;  // a barycentric weight below this is zero

Vec3d toVdb(const Point& p) { return Vec3d(p.x(), p.y(), p.z()); }

// Barycentric weights of p (on the triangle's plane) in triangle abc (Ericson, Real-Time
// Collision Detection, 3.4), clamped to [0, 1] against round-off.
Vec3d barycentric(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const Vec3d v0 = b - a, v1 = c - a, v2 = p - a;
    const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
    const double d20 = v2.dot(v0), d21 = v2.dot(v1);
    const double den = d00 * d11 - d01 * d01;
    double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
    v = std::clamp(v, 0.0, 1.0);
    w = std::clamp(w, 0.0, 1.0);
    return Vec3d(std::max(0.0, 1.0 - v - w), v, w);
}

// Interior angle of triangle abc at a.
double angleAt(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const Vec3d u = (b - a).unitSafe(), v = (c - a).unitSafe();
    return std::atan2(u.cross(v).length(), u.dot(v));
}

}  // namespace

struct MeshSdf::Impl {
    TriangleMesh mesh;
    std::vector<Triangle> triangles;  // CGAL copies, referenced by the tree's primitives
    Tree tree;
    std::vector<Vec3d> faceNormal;    // unit, per triangle
    std::vector<Vec3d> edgeNormal;    // 3 per triangle: edge k is opposite corner k
    std::vector<char> edgeBorder;     // 3 per triangle
    std::vector<Vec3d> vertexNormal;  // angle-weighted, per point
    std::vector<char> vertexBorder;
    int64_t borderEdges = 0;

    // A closed mesh that intersects itself (or was not checked): the winding number, the
    // triangles around each point (CSR), and which triangles have clean sides — −1 not
    // yet known, 0 no, 1 yes; filled lazily, only for the triangles a query lands on.
    std::unique_ptr<WindingNumber> winding;
    std::vector<uint32_t> pointFaceStart, pointFaces;
    std::unique_ptr<std::atomic<int8_t>[]> cleanState;

    struct Query {
        ClosestPoint c;
        double phi = 0;
        Hint hint;
        bool signByWinding = false;  // the pseudo-normal's sign was not trusted
    };

    // Triangle f has clean sides when no triangle sharing none of its corners crosses it
    // and the winding number on it (without it) lies between 0 and 1: outside it is 0,
    // inside 1, so the side of it a point is on is the point's inside or outside.
    bool triangleClean(int64_t f) const {
        const int8_t known = cleanState[size_t(f)].load(std::memory_order_relaxed);
        if (known >= 0) return known == 1;
        const auto& t = mesh.triangles[size_t(f)];
        std::vector<Tree::Primitive_id> hits;
        tree.all_intersected_primitives(triangles[size_t(f)], std::back_inserter(hits));
        bool clean = true;
        for (const auto& h : hits) {
            const auto& u = mesh.triangles[size_t(h - triangles.begin())];
            const bool sharesCorner = std::any_of(u.begin(), u.end(), [&](uint32_t c) {
                return c == t[0] || c == t[1] || c == t[2];
            });
            if (!sharesCorner) {
                clean = false;
                break;
            }
        }
        if (clean) {
            const Vec3d centre = (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]]) / 3.0;
            const double w = winding->at(centre, f);
            clean = w > 0 && w < 1;
        }
        cleanState[size_t(f)].store(clean ? 1 : 0, std::memory_order_relaxed);
        return clean;
    }

    // Every triangle around point v has clean sides.
    bool pointClean(uint32_t v) const {
        for (uint32_t i = pointFaceStart[v]; i < pointFaceStart[v + 1]; ++i)
            if (!triangleClean(pointFaces[i])) return false;
        return true;
    }

    // Closest point and signed distance; `hint` (a previous answer) speeds the search.
    Query query(const Vec3d& x, const Hint* hint) const {
        const Point q(x[0], x[1], x[2]);
        Query r;
        r.hint = hint ? tree.closest_point_and_primitive(q, *hint) : tree.closest_point_and_primitive(q);
        const int64_t f = int64_t(r.hint.second - triangles.begin());
        const auto& t = mesh.triangles[f];
        r.c.triangle = f;
        r.c.point = toVdb(r.hint.first);
        r.c.barycentric = barycentric(r.c.point, mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
        r.c.distance = (x - r.c.point).length();
        // The feature: corners with weight ~0 are not on it.
        const Vec3d& b = r.c.barycentric;
        const int zeros = (b[0] <= kFeatureEps) + (b[1] <= kFeatureEps) + (b[2] <= kFeatureEps);
        Vec3d n;
        if (zeros == 0) {
            n = faceNormal[f];
        } else if (zeros == 1) {
            const int k = b[0] <= kFeatureEps ? 0 : (b[1] <= kFeatureEps ? 1 : 2);
            n = edgeNormal[3 * f + k];
            r.c.onBorder = edgeBorder[3 * f + k];
        } else {
            const int k = b[0] > kFeatureEps ? 0 : (b[1] > kFeatureEps ? 1 : 2);
            n = vertexNormal[t[k]];
            r.c.onBorder = vertexBorder[t[k]];
        }
        bool inside = n.dot(x - r.c.point) < 0;
        // The feature's sides (mesh_sdf.h, "Sign"): an edge's or a vertex's through the
        // triangles around its corners.
        if (winding) {
            bool clean;
            if (zeros == 0) {
                clean = triangleClean(f);
            } else if (zeros == 1) {
                const int k = b[0] <= kFeatureEps ? 0 : (b[1] <= kFeatureEps ? 1 : 2);
                clean = pointClean(t[(k + 1) % 3]) && pointClean(t[(k + 2) % 3]);
            } else {
                clean = pointClean(t[b[0] > kFeatureEps ? 0 : (b[1] > kFeatureEps ? 1 : 2)]);
            }
            if (!clean) {
                inside = winding->at(x) > 0.5;
                r.signByWinding = true;
            }
        }
        r.phi = inside ? -r.c.distance : r.c.distance;
        return r;
    }
};

MeshSdf::MeshSdf(TriangleMesh mesh) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.mesh = std::move(mesh);
    const auto& P = m.mesh.points;
    const auto& T = m.mesh.triangles;
    CAPILLARY_REQUIRE(!T.empty(), m.mesh.source, "the mesh has no triangles");
    const size_t nf = T.size();

    // Face normals, and the angle-weighted vertex pseudo-normals.
    m.faceNormal.resize(nf);
    m.vertexNormal.assign(P.size(), Vec3d(0.0));
    m.vertexBorder.assign(P.size(), 0);
    for (size_t f = 0; f < nf; ++f) {
        const Vec3d &a = P[T[f][0]], &b = P[T[f][1]], &c = P[T[f][2]];
        const Vec3d n = (b - a).cross(c - a).unitSafe();
        m.faceNormal[f] = n;
        m.vertexNormal[T[f][0]] += angleAt(a, b, c) * n;
        m.vertexNormal[T[f][1]] += angleAt(b, c, a) * n;
        m.vertexNormal[T[f][2]] += angleAt(c, a, b) * n;
    }

    // Edge pseudo-normals: the sum of the normals of the faces sharing the edge (two on
    // a manifold, one on a border, more on a non-manifold edge).
    auto key = [](uint32_t u, uint32_t v) {
        return (uint64_t(std::min(u, v)) << 32) | uint64_t(std::max(u, v));
    };
    struct EdgeSum {
        Vec3d n{0.0};
        int faces = 0;
    };
    std::unordered_map<uint64_t, EdgeSum> edges;
    edges.reserve(3 * nf);
    for (size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            EdgeSum& e = edges[key(T[f][(k + 1) % 3], T[f][(k + 2) % 3])];
            e.n += m.faceNormal[f];
            ++e.faces;
        }
    m.edgeNormal.resize(3 * nf);
    m.edgeBorder.resize(3 * nf);
    for (size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            const uint32_t u = T[f][(k + 1) % 3], v = T[f][(k + 2) % 3];
            const EdgeSum& e = edges[key(u, v)];
            m.edgeNormal[3 * f + k] = e.n;
            m.edgeBorder[3 * f + k] = e.faces == 1;
            if (e.faces == 1) m.vertexBorder[u] = m.vertexBorder[v] = 1;
        }
    for (const auto& [k, e] : edges) m.borderEdges += e.faces == 1;

    // The AABB tree, built (with its k-d tree for distance queries) before any query so
    // that queries from many threads only read it.
    m.triangles.reserve(nf);
    for (const auto& t : T)
        m.triangles.emplace_back(Point(P[t[0]][0], P[t[0]][1], P[t[0]][2]),
                                 Point(P[t[1]][0], P[t[1]][1], P[t[1]][2]),
                                 Point(P[t[2]][0], P[t[2]][1], P[t[2]][2]));
    m.tree.insert(m.triangles.cbegin(), m.triangles.cend());
    m.tree.build();
    m.tree.accelerate_distance_queries();

    // A closed mesh that may intersect itself: signs by the winding number where the
    // closest feature's sides are not clean.
    if (m.borderEdges == 0 && m.mesh.selfIntersectionCheck != 0) {
        m.winding = std::make_unique<WindingNumber>(P, T);
        m.pointFaceStart.assign(P.size() + 1, 0);
        for (const auto& t : T)
            for (uint32_t c : t) ++m.pointFaceStart[c + 1];
        for (size_t v = 0; v < P.size(); ++v) m.pointFaceStart[v + 1] += m.pointFaceStart[v];
        m.pointFaces.resize(3 * nf);
        std::vector<uint32_t> next(m.pointFaceStart.begin(), m.pointFaceStart.end() - 1);
        for (size_t f = 0; f < nf; ++f)
            for (uint32_t c : T[f]) m.pointFaces[next[c]++] = uint32_t(f);
        m.cleanState = std::make_unique<std::atomic<int8_t>[]>(nf);
        for (size_t f = 0; f < nf; ++f) m.cleanState[f].store(-1, std::memory_order_relaxed);
    }
}

MeshSdf::~MeshSdf() = default;

const TriangleMesh& MeshSdf::mesh() const { return impl_->mesh; }
bool MeshSdf::isClosed() const { return impl_->borderEdges == 0; }
bool MeshSdf::signsByWindingNumber() const { return impl_->winding != nullptr; }
int64_t MeshSdf::borderEdges() const { return impl_->borderEdges; }

ClosestPoint MeshSdf::closestPoint(const Vec3d& x) const { return impl_->query(x, nullptr).c; }
double MeshSdf::signedDistance(const Vec3d& x) const { return impl_->query(x, nullptr).phi; }

namespace {

// The per-point fields of buildBand: one finite value per mesh point.
void checkSurfaceFields(const TriangleMesh& mesh, const SurfaceFields* fields) {
    if (!fields) return;
    auto checkCount = [&](size_t n, const char* what) {
        CAPILLARY_REQUIRE(n == mesh.points.size(), mesh.source,
                          fmt::format("buildBand: {} point {} for {} mesh points", n, what, mesh.points.size()));
    };
    if (const auto* pv = fields->pointVelocity) {
        checkCount(pv->size(), "velocities");
        for (size_t i = 0; i < pv->size(); ++i) {
            const Vec3d& v = (*pv)[i];
            CAPILLARY_REQUIRE(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]), mesh.source,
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
T atSurfacePoint(const TriangleMesh& mesh, const std::vector<T>& pointValue, const ClosestPoint& c) {
    const auto& t = mesh.triangles[size_t(c.triangle)];
    const Vec3d& b = c.barycentric;
    return b[0] * pointValue[t[0]] + b[1] * pointValue[t[1]] + b[2] * pointValue[t[2]];
}

}  // namespace

openvdb::FloatGrid::Ptr MeshSdf::buildBand(const openvdb::math::Transform& transform, double halfWidthVoxels,
                                           const openvdb::MaskGrid* where, BandStats* stats,
                                           SurfaceFields* fields) const {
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
                    for (int k = a8[2]; k <= b[2]; k += 8) candidates.touchLeaf(openvdb::Coord(i, j, k));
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
    std::vector<std::unique_ptr<VelocityLeaf>> velocityLeaves(pointVelocity ? leaves.leafCount() : 0);
    std::vector<std::unique_ptr<LeafT>> angleLeaves(pointAngle ? leaves.leafCount() : 0);
    const float angleBackground = fields ? float(fields->contactAngleBackground) : 0.f;
    leaves.foreach([&](LeafT& leaf, size_t leafIndex) {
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
        const Impl::Query centre = m.query(transform.indexToWorld(o.asVec3d() + Vec3d(3.5)), nullptr);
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
        stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return grid;
}

}  // namespace capillary
