// capillary/geometry/triangle_mesh.cpp — see triangle_mesh.h.
#include "capillary/geometry/triangle_mesh.h"

#include "capillary/core/error.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <filesystem>
#include <map>
#include <numeric>

namespace capillary {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Polygon = std::vector<std::size_t>;
namespace PMP = CGAL::Polygon_mesh_processing;

// Zero area: a repeated corner, or |e1 × e2| ≤ 1e-12 |longest edge|² (collinear to
// round-off; such a face has no normal and would poison the pseudo-normals).
bool zeroArea(const openvdb::Vec3d& a, const openvdb::Vec3d& b, const openvdb::Vec3d& c) {
    const openvdb::Vec3d e1 = b - a, e2 = c - a, e3 = c - b;
    const double longest2 = std::max({e1.lengthSqr(), e2.lengthSqr(), e3.lengthSqr()});
    return e1.cross(e2).length() <= 1e-12 * longest2;
}

// PMP::does_self_intersect needs a mesh; a soup that is not an orientable manifold
// (some scans) cannot become one, and is then not checked (-1).
int selfIntersects(const TriangleMesh& m) {
    std::vector<Point> pts;
    pts.reserve(m.points.size());
    for (const auto& p : m.points) pts.emplace_back(p[0], p[1], p[2]);
    std::vector<Polygon> polys;
    polys.reserve(m.triangles.size());
    for (const auto& t : m.triangles) polys.push_back({t[0], t[1], t[2]});
    if (!PMP::is_polygon_soup_a_polygon_mesh(polys)) return -1;
    CGAL::Surface_mesh<Point> sm;
    PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);
    return PMP::does_self_intersect(sm) ? 1 : 0;
}

// CGAL's STL reader merges corners through an ordered map, where a NaN compares equal
// to anything: a NaN corner silently becomes another point. Binary STL is therefore
// checked here first (ASCII STL with "nan" fails CGAL's parse, and so do OFF/OBJ/PLY).
void checkBinaryStlFinite(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char header[80] = {};
    uint32_t count = 0;
    if (!in.read(header, 80) || std::string(header, 5) == "solid") return;  // ASCII: CGAL's job
    if (!in.read(reinterpret_cast<char*>(&count), 4)) return;
    for (uint32_t t = 0; t < count; ++t) {
        float v[12];
        uint16_t attribute;
        if (!in.read(reinterpret_cast<char*>(v), sizeof v) ||
            !in.read(reinterpret_cast<char*>(&attribute), 2))
            return;  // truncated: CGAL reports it
        for (int c = 0; c < 3; ++c)
            for (int a = 0; a < 3; ++a)
                if (!std::isfinite(v[3 + 3 * c + a]))
                    throw Error(
                        path,
                        fmt::format("face {} corner {} has a non-finite coordinate ({}, {}, {})", t,
                                    c, v[3 + 3 * c], v[4 + 3 * c], v[5 + 3 * c]));
    }
}

// Six times the volume enclosed by the triangles, seen from the bounding box centre:
// positive when the faces are counter-clockwise seen from outside (exact for a closed
// mesh; for one with small holes, such as a head open at the neck, the sign is still
// the orientation's).
double signedVolume6(const TriangleMesh& m) {
    const openvdb::Vec3d c = m.bounds().getCenter();
    double v = 0;
    for (const auto& t : m.triangles)
        v += (m.points[t[0]] - c).dot((m.points[t[1]] - c).cross(m.points[t[2]] - c));
    return v;
}

}  // namespace

openvdb::BBoxd TriangleMesh::bounds() const {
    openvdb::BBoxd b;  // empty (min > max)
    for (const auto& p : points) b.expand(p);
    return b;
}

TriangleMesh loadTriangleMesh(const std::string& path, double scale, const openvdb::Vec3d& offset,
                              const LoadMeshOptions& options) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(path, "cannot read the mesh file: no such file");
    if (fs::is_directory(path, ec))
        throw Error(path, "cannot read the mesh file: it is a directory");
    CAPILLARY_REQUIRE(std::isfinite(scale) && scale > 0, path,
                      fmt::format("mesh scale must be finite and > 0, got {}", scale));

    std::string ext = fs::path(path).extension().string();
    for (auto& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    if (ext == ".stl") checkBinaryStlFinite(path);

    // 1. Read the soup (CGAL picks the reader from the extension).
    std::vector<Point> pts;
    std::vector<Polygon> polys;
    bool ok = false;
    try {
        ok = CGAL::IO::read_polygon_soup(path, pts, polys, CGAL::parameters::verbose(false));
    } catch (const std::exception& e) {
        throw Error(path, fmt::format("cannot read the mesh file: {}", e.what()));
    }
    if (!ok)
        throw Error(path,
                    "cannot read the mesh file: not a valid OFF, OBJ, PLY or STL mesh "
                    "(bad syntax, non-numeric or NaN/Inf coordinates, or unknown extension)");
    if (polys.empty()) throw Error(path, "the mesh has no faces");

    // 2. Coordinates: finite after scale and offset, named by the file's vertex index.
    TriangleMesh m;
    m.source = path;
    m.points.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const openvdb::Vec3d p(pts[i].x(), pts[i].y(), pts[i].z());
        const openvdb::Vec3d w = scale * p + offset;
        if (!std::isfinite(w[0]) || !std::isfinite(w[1]) || !std::isfinite(w[2]))
            throw Error(path, fmt::format("vertex {} has a non-finite coordinate ({}, {}, {})", i,
                                          p[0], p[1], p[2]));
        m.points.push_back(w);
    }
    for (std::size_t f = 0; f < polys.size(); ++f) {
        if (polys[f].size() < 3)
            throw Error(
                path, fmt::format("face {} has {} corners (need at least 3)", f, polys[f].size()));
        for (std::size_t c : polys[f])
            if (c >= pts.size())
                throw Error(
                    path, fmt::format("face {} uses vertex {}, but the file has {} vertices", f, c,
                                      pts.size()));
    }

    // 3. Merge duplicate points (exact equality) so faces share corners. Indices of
    // vertices in messages after this point are those of the merged list.
    const std::vector<Point> filePoints = pts;
    m.mergedDuplicatePoints = int64_t(PMP::merge_duplicate_points_in_polygon_soup(pts, polys));
    m.pointOfFileVertex.resize(filePoints.size());
    if (m.mergedDuplicatePoints > 0) {
        m.points.clear();
        std::map<Point, uint32_t> pointAt;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            m.points.push_back(scale * openvdb::Vec3d(pts[i].x(), pts[i].y(), pts[i].z()) + offset);
            pointAt.emplace(pts[i], uint32_t(i));
        }
        for (std::size_t v = 0; v < filePoints.size(); ++v)
            m.pointOfFileVertex[v] = pointAt.at(filePoints[v]);
    } else {
        std::iota(m.pointOfFileVertex.begin(), m.pointOfFileVertex.end(), 0u);
    }

    // 4. Fan-triangulate; drop zero-area triangles, counted per file face.
    int64_t firstRemoved = -1;
    for (std::size_t f = 0; f < polys.size(); ++f) {
        const Polygon& poly = polys[f];
        bool removedAny = false;
        for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
            const std::array<uint32_t, 3> t{uint32_t(poly[0]), uint32_t(poly[k]),
                                            uint32_t(poly[k + 1])};
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
                zeroArea(m.points[t[0]], m.points[t[1]], m.points[t[2]])) {
                removedAny = true;
                continue;
            }
            m.triangles.push_back(t);
            m.sourceFace.push_back(int64_t(f));
        }
        if (removedAny) {
            ++m.removedZeroAreaFaces;
            if (firstRemoved < 0) firstRemoved = int64_t(f);
        }
    }
    if (m.removedZeroAreaFaces > 0)
        spdlog::warn("{}: removed {} zero-area face(s) (first: face {})", path,
                     m.removedZeroAreaFaces, firstRemoved);
    if (m.triangles.empty()) throw Error(path, "every face of the mesh has zero area");

    // 5. Orientation: pseudo-normal signs need the faces counter-clockwise seen from
    // outside; a mesh wound the other way (head.off is) is reversed.
    if (signedVolume6(m) < 0) {
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
        m.reversedOrientation = true;
        spdlog::info("{}: faces are wound inward (negative enclosed volume); reversed", path);
    }

    // 6. Self-intersections: a warning (the SDF takes the winding number's sign near
    // them, mesh_sdf.h).
    if (options.checkSelfIntersections) {
        m.selfIntersectionCheck = selfIntersects(m);
        if (m.selfIntersectionCheck == 1)
            spdlog::warn(
                "{}: the mesh intersects itself; where parts overlap, the collider is their "
                "union (signs from the winding number there)",
                path);
        else if (m.selfIntersectionCheck < 0)
            spdlog::warn("{}: the mesh is not a manifold surface; self-intersections not checked",
                         path);
    } else {
        m.selfIntersectionCheck = -1;
    }
    return m;
}

void checkPlausibleSize(const TriangleMesh& mesh, double dx, double minVoxels, double maxVoxels) {
    CAPILLARY_REQUIRE(dx > 0 && std::isfinite(dx), mesh.source,
                      fmt::format("dx must be > 0, got {}", dx));
    const openvdb::BBoxd b = mesh.bounds();
    const openvdb::Vec3d e = b.extents();
    const double extent = std::max({e[0], e[1], e[2]});
    const double voxels = extent / dx;
    if (voxels >= minVoxels && voxels <= maxVoxels) return;
    // Suggest the power of ten that brings the extent nearest to half a metre (a head,
    // a hand, a body are 0.1–2 m) while staying inside the limits.
    double suggestion = std::pow(10.0, std::round(std::log10(0.5 / std::max(extent, 1e-300))));
    while (extent * suggestion / dx > maxVoxels) suggestion /= 10;
    while (extent * suggestion / dx < minVoxels) suggestion *= 10;
    throw Error(
        mesh.source,
        fmt::format("the mesh is {:.4g} m across ({:.4g} voxels of dx = {:.4g} m), outside the "
                    "plausible [{:.4g}, {:.4g}] voxels: are its units metres? Multiply `scale` "
                    "by {:g} (the mesh becomes {:.4g} m across)",
                    extent, voxels, dx, minVoxels, maxVoxels, suggestion, extent * suggestion));
}

}  // namespace capillary
