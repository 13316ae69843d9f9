// capillary/geometry/triangle_mesh.h — a collider's surface read from a mesh file and
// checked before anything runs.
//
//   TriangleMesh m = loadTriangleMesh("head.off", 0.0135, {0, 0, 0});
//   checkPlausibleSize(m, 4e-4);        // throws if the mesh is absurd at this dx
//
// Reading is CGAL's (CGAL::IO::read_polygon_soup: OFF, OBJ, PLY, STL, by extension).
// World position = scale · file position + offset. Duplicate points are merged (STL
// stores every triangle's corners separately) so that faces share vertices and the
// pseudo-normals of mesh_sdf.h see the mesh's edges.
//
// Polygons with more than three corners are split into a fan around their first corner
// (exact for convex polygons, which is what OBJ/OFF/PLY quads and n-gons from scanners
// and DCC exports are; a non-convex polygon would need PMP::triangulate_faces on a
// Surface_mesh, which also needs the soup to be manifold — a scan often is not).
//
// Checks, each a capillary::Error naming the file and the element (0-based indices as
// in the file):
//   * unreadable file (missing, not a mesh, bad syntax, unknown extension) — error;
//   * a NaN or Inf coordinate (after scale and offset) — error naming the vertex (binary
//     STL: the face and corner, checked before CGAL, whose STL reader would merge a NaN
//     corner into another point);
//   * a face corner index out of range, or no faces — error;
//   * zero-area faces (repeated corners, or collinear: |e1 × e2| ≤ 1e-12 |e_max|²)
//     — removed, their count logged as a warning (spdlog) and kept in the result;
//   * faces wound inward (negative enclosed volume seen from the bounding box centre)
//     — reversed, logged: the SDF's sign needs outward (counter-clockwise) faces;
//   * self-intersections (CGAL PMP::does_self_intersect, when the soup forms a
//     manifold mesh) — warned, not fatal: scans often have a few.
#pragma once

#include <openvdb/openvdb.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace capillary {

struct TriangleMesh {
    std::string source;                              // the file it came from
    std::vector<openvdb::Vec3d> points;              // world units
    std::vector<std::array<uint32_t, 3>> triangles;  // corners, counter-clockwise seen from outside
    std::vector<int64_t> sourceFace;                 // the file's face index of each triangle
    std::vector<uint32_t> pointOfFileVertex;         // the point each vertex of the file became
    int64_t removedZeroAreaFaces = 0;
    int64_t mergedDuplicatePoints = 0;
    bool reversedOrientation = false;  // the file's faces were wound inward and got reversed
    int selfIntersectionCheck = 0;     // 1 intersects, 0 does not, -1 not checked (non-manifold)

    openvdb::BBoxd bounds() const;
};

struct LoadMeshOptions {
    bool checkSelfIntersections = true;
};

TriangleMesh loadTriangleMesh(const std::string& path, double scale = 1.0,
                              const openvdb::Vec3d& offset = openvdb::Vec3d(0.0),
                              const LoadMeshOptions& options = {});

// The mesh's largest extent must span between `minVoxels` and `maxVoxels` voxels of size
// dx: fewer and the grid cannot see it, more and its band would not fit in memory
// (head.off is 17.4 units tall: read as metres at dx = 0.4 mm that is 43 500 voxels).
// The error says how large the mesh is and suggests the `scale` that would make it a
// body part of plausible size.
void checkPlausibleSize(const TriangleMesh& mesh, double dx, double minVoxels = 2.0,
                        double maxVoxels = 2.0e4);

}  // namespace capillary
