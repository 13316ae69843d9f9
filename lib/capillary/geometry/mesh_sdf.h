// capillary/geometry/mesh_sdf.h — the signed distance to a triangle mesh collider, and
// its narrow band on an OpenVDB grid.
//
//   MeshSdf sdf(loadTriangleMesh("man.off", 1.8));
//   double phi = sdf.signedDistance(x);                    // world units, < 0 inside
//   ClosestPoint c = sdf.closestPoint(x);                  // triangle, barycentrics, point
//   FloatGrid::Ptr band = sdf.buildBand(*geometry.transform(), 3.0);          // full band
//   FloatGrid::Ptr local = sdf.buildBand(*geometry.transform(), 3.0, &fluid); // near fluid
//   SurfaceFields f; f.pointVelocity = &pointVelocity;     // and the solid's velocity on it
//   FloatGrid::Ptr moving = sdf.buildBand(xform, 3.0, &fluid, nullptr, &f);   // f.velocity
//
// Distance: to the closest point of the mesh, found by a CGAL AABB tree over the
// triangles (Epick kernel, distance queries accelerated by its k-d tree).
//
// Sign: Bærentzen & Aanæs 2005 ("Signed distance computation using the angle weighted
// pseudonormal"): sign(n · (x − p)), with p the closest point and n the pseudo-normal of
// the feature p lies on — the face normal inside a face, the sum of the two face normals
// on an edge, the angle-weighted sum of the incident face normals at a vertex. For a
// closed, consistently oriented mesh this is the exact inside/outside test everywhere;
// for an open mesh (head.off is open at the neck) it is right wherever the closest point
// is not on the border, i.e. everywhere near the surface except around the rim. The
// feature is found from the barycentrics of p (a weight ≤ 1e-7 puts p on an edge or
// a vertex).
// A closed mesh that intersects itself (TriangleMesh::selfIntersectionCheck ≠ 0: it does,
// or was not checked) — a character's armpits, fingers in a fist: there the pseudo-normal
// gives the side of the closest part, which may lie inside another part. The sign is
// right whenever the closest feature's triangles have clean sides — nothing crosses them
// and the generalised winding number (winding_number.h) is 0 on their outside and 1 on
// their inside — because the segment from x to p crosses no surface (any crossing would
// be closer than p). Those triangles are found lazily, one AABB intersection query and
// one winding number each, for the triangles queries land on; where the feature touches
// one that is not clean, the sign is the winding number's (> ½ inside: a part overlapping
// another is inside, the union of the parts is the solid). Not covered: two triangles
// sharing a corner that fold through each other (the crossing test skips neighbours).
// Open meshes keep the pseudo-normal (their winding number is not an integer).
//
// The band: voxels (centres at integer index coordinates of `transform`, a uniform
// linear transform) with |φ| < halfWidthVoxels·dx are active and hold φ; the rest hold
// ±halfWidthVoxels·dx (tools::signedFloodFill, then pruneLevelSet), so the grid is an
// OpenVDB level set. Work: the leaves touched by the triangles' boxes (dilated by the
// band) are candidates; a leaf whose centre is farther than the band plus its
// half-diagonal is skipped with one query; the others are filled voxel by voxel, each
// query hinted by the previous voxel's closest point and skipped where φ's
// 1-Lipschitz bound (from the leaf centre, or the previous voxel of the z-row) already
// puts it outside the band; leaves in parallel (TBB, through
// tree::LeafManager) — results are independent of the thread count.
// Open meshes: at voxels whose closest point is on the border and farther than one
// voxel from it there is no surface to be inside or outside of (the sign would jump
// across the plane of the rim faces), so the band stops there: they stay inactive.
// `where` (optional, same transform): only voxels of `where` dilated by
// ceil(halfWidthVoxels) + 1 voxels are computed — the collider band near the fluid, not
// over the whole mesh; every leaf of that region is computed (far from the mesh with
// one query for its sign), so signs hold throughout it. Outside it the grid holds
// ±background with signs from signedFloodFill, which a partial band cannot be trusted
// for.
// Surface fields (optional, `fields`): values given per mesh point are carried onto
// grids on the same transform, active exactly on φ's active voxels, holding
// Σ_k b_k·value[corner_k] with b the barycentrics of that voxel's closest point — the
// value at the surface point the voxel's φ measures to, from the query φ already made (no
// extra queries; a few flops and the grids' memory).
//  * Solid velocity (DESIGN stage 1): pointVelocity (m/s) gives `velocity`, background 0.
//    With the mesh at t + dt and pointVelocity = (x(t + dt) − x(t))/dt (forward
//    differencing, ColliderMotion) the velocity interpolates linearly over each triangle
//    exactly as the points moved, so the boundary condition and the motion agree.
//  * Contact angle (DESIGN stage 4, geometry/wetting.h): pointContactAngle (radians) gives
//    `contactAngle`, background contactAngleBackground (the collider's own angle).
#pragma once

#include "capillary/geometry/triangle_mesh.h"

#include <openvdb/openvdb.h>

#include <memory>
#include <vector>

namespace capillary {

struct ClosestPoint {
    int64_t triangle = -1;            // index into TriangleMesh::triangles
    openvdb::Vec3d barycentric{0.0};  // weights of the triangle's three corners
    openvdb::Vec3d point{0.0};        // world position, = Σ barycentric_k · corner_k
    double distance = 0;              // |x − point|
    bool onBorder = false;            // point lies on a border edge or vertex (open mesh)
};

struct SurfaceFields {
    const std::vector<openvdb::Vec3d>* pointVelocity = nullptr;  // in: m/s per mesh point
    const std::vector<double>* pointContactAngle = nullptr;      // in: radians per mesh point
    double contactAngleBackground = 0;                           // in: radians
    openvdb::Vec3fGrid::Ptr velocity;                            // out, if pointVelocity
    openvdb::FloatGrid::Ptr contactAngle;                        // out, if pointContactAngle
};

struct BandStats {
    int64_t candidateLeaves = 0, skippedLeaves = 0, queries = 0, activeVoxels = 0, rimCutVoxels = 0;
    int64_t windingSigns = 0;  // queries whose sign came from the winding number
    double seconds = 0;
};

class MeshSdf {
public:
    explicit MeshSdf(TriangleMesh mesh);
    ~MeshSdf();
    MeshSdf(const MeshSdf&) = delete;
    MeshSdf& operator=(const MeshSdf&) = delete;

    const TriangleMesh& mesh() const;
    bool isClosed() const;              // no border edges
    bool signsByWindingNumber() const;  // closed and self-intersecting (or unchecked)
    int64_t borderEdges() const;

    ClosestPoint closestPoint(const openvdb::Vec3d& x) const;
    double signedDistance(const openvdb::Vec3d& x) const;

    openvdb::FloatGrid::Ptr buildBand(const openvdb::math::Transform& transform,
                                      double halfWidthVoxels,
                                      const openvdb::MaskGrid* where = nullptr,
                                      BandStats* stats = nullptr,
                                      SurfaceFields* fields = nullptr) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace capillary
