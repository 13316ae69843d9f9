// capillary/geometry/mesh_sdf_impl.h — private: what a MeshSdf holds (the mesh, its CGAL
// AABB tree and pseudo-normals, the winding number for self-intersecting meshes), shared
// by the queries and signs (mesh_sdf.cpp) and the band builder (mesh_sdf_band.cpp).
#pragma once

#include "capillary/geometry/mesh_sdf.h"
#include "capillary/geometry/winding_number.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <atomic>
#include <memory>
#include <vector>

namespace capillary {

namespace mesh_sdf_detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Hint = Tree::Point_and_primitive_id;

}  // namespace mesh_sdf_detail

struct MeshSdf::Impl {
    using Triangle = mesh_sdf_detail::Triangle;
    using Tree = mesh_sdf_detail::Tree;
    using Hint = mesh_sdf_detail::Hint;
    using Vec3d = openvdb::Vec3d;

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
    bool triangleClean(int64_t f) const;

    // Every triangle around point v has clean sides.
    bool pointClean(uint32_t v) const;

    // Closest point and signed distance; `hint` (a previous answer) speeds the search.
    Query query(const Vec3d& x, const Hint* hint) const;
};

}  // namespace capillary
