// capillary/geometry/mesh_sdf.cpp — see mesh_sdf.h: the CGAL queries and signs (the band
// is built in mesh_sdf_band.cpp).
#include "capillary/geometry/mesh_sdf.h"

#include "capillary/core/error.h"
#include "capillary/geometry/mesh_sdf_impl.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <unordered_map>

namespace capillary {

namespace {

using mesh_sdf_detail::Point;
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

bool MeshSdf::Impl::triangleClean(int64_t f) const {
    const int8_t known = cleanState[size_t(f)].load(std::memory_order_relaxed);
    if (known >= 0) return known == 1;
    const auto& t = mesh.triangles[size_t(f)];
    std::vector<Tree::Primitive_id> hits;
    tree.all_intersected_primitives(triangles[size_t(f)], std::back_inserter(hits));
    bool clean = true;
    for (const auto& h : hits) {
        const auto& u = mesh.triangles[size_t(h - triangles.begin())];
        const bool sharesCorner = std::any_of(
            u.begin(), u.end(), [&](uint32_t c) { return c == t[0] || c == t[1] || c == t[2]; });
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

bool MeshSdf::Impl::pointClean(uint32_t v) const {
    for (uint32_t i = pointFaceStart[v]; i < pointFaceStart[v + 1]; ++i)
        if (!triangleClean(pointFaces[i])) return false;
    return true;
}

MeshSdf::Impl::Query MeshSdf::Impl::query(const Vec3d& x, const Hint* hint) const {
    const Point q(x[0], x[1], x[2]);
    Query r;
    r.hint =
        hint ? tree.closest_point_and_primitive(q, *hint) : tree.closest_point_and_primitive(q);
    const int64_t f = int64_t(r.hint.second - triangles.begin());
    const auto& t = mesh.triangles[f];
    r.c.triangle = f;
    r.c.point = toVdb(r.hint.first);
    r.c.barycentric =
        barycentric(r.c.point, mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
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

}  // namespace capillary
