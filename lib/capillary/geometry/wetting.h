// capillary/geometry/wetting.h — which contact angle holds where on a collider's surface
// (skin, lips and hair wet differently).
//
//   double theta = surfaceContactAngle(collider, p);        // radians at surface point p
//   std::vector<double> a = vertexContactAngles(collider, rest);   // radians per mesh point
//
// A collider's `contact_angle` holds on all of its surface except where
//  * `contact_angle_regions` cover a point: the first region (box or sphere) holding it
//    (signed distance ≤ 0) gives the angle;
//  * `contact_angle_vertices` (meshes) gives a value per vertex of the mesh file: it
//    overrides both.
// A mesh evaluates its regions at its rest points (scale · file + offset, the first frame
// of a sequence, before any keyframe), so the angles are attributes of the vertices: they
// move with an animated skin, and between vertices they are linear over each triangle —
// carried onto the collider's band with the solid velocity (MeshSdf::buildBand's surface
// fields). An analytic collider evaluates its regions at the surface point nearest the
// voxel (SolidSet::contactAngle).
// A collider without contact_angle has no angle anywhere (NaN: no extrapolation); the
// scene loader refuses regions or a vertex file without it.
//
// The vertex file is text: one number (degrees, 0–180) per vertex of the mesh file in its
// order, separated by white space; '#' starts a comment to the end of the line. Errors
// name the file and the line: a token that is not a number, a value out of range, a count
// that is not the file's vertex count. Vertices the mesh reader merged (STL corners at
// one position) take the first of their values.
#pragma once

#include "capillary/core/scene.h"
#include "capillary/geometry/triangle_mesh.h"

#include <openvdb/openvdb.h>

#include <string>
#include <vector>

namespace capillary {

// Whether the angle varies over the collider (regions or a vertex file).
bool hasVaryingContactAngle(const Collider& collider);

// Radians of the collider's own contact_angle (where no region holds); NaN without one.
double backgroundContactAngle(const Collider& collider);

// Radians at the surface point p (world; a mesh's rest coordinates); NaN without
// contact_angle. Regions only: the vertex file is a mesh's (vertexContactAngles).
double surfaceContactAngle(const Collider& collider, const openvdb::Vec3d& p);

// Radians per point of `rest` (the collider's mesh at rest, geometry/collider_motion.h).
std::vector<double> vertexContactAngles(const Collider& collider, const TriangleMesh& rest);

// The vertex file: `vertices` numbers in degrees, checked as above.
std::vector<double> readVertexContactAngles(const std::string& path, size_t vertices);

}  // namespace capillary
