// capillary/geometry/collider_motion.h — a mesh collider's surface over time: a single
// static mesh, a numbered sequence of meshes, or one mesh moved by rigid keyframes.
//
//   ColliderMotion motion(collider.mesh, "colliders[0].mesh");   // loads and checks
//   std::vector<openvdb::Vec3d> p0 = motion.pointsAt(t), p1 = motion.pointsAt(t + dt);
//   TriangleMesh m1 = motion.meshAt(t + dt);      // topology of mesh(), points at t + dt
//   double vmax = motion.maxPointSpeed(t, t + frame);   // for the time-step limit
//
// Every frame of a sequence is read before the run (the file names are the pattern
// printed with each frame number) with the checks of triangle_mesh.h, and must have the
// first frame's topology: the same number of points and the same triangles (an error
// names the file, the frame and the first point count or triangle that differs).
// Vertex positions are linear in time between frames (the talk, §3; DESIGN stage 1).
// Rigid keyframes: x(t) = R(t)(x_rest − pivot) + pivot + T(t), T linear and R a slerp
// between keyframes; keyframe times must increase (error naming the keyframe).
//
// The slerp is of the keyframes' quaternions (cos θ/2, sin θ/2·axis) as written, without
// flipping one to take the shorter arc: about a common axis the angle is then linear in
// time exactly as the keyframes' degrees say (0° → 270° turns 270°, not −90°), and a step
// of a full turn or more about one axis, which a quaternion cannot tell from a smaller
// one, is an error asking for a keyframe between (OpenVDB's math::slerp; its angular
// speed is constant between keyframes).
// Before the first frame or keyframe and after the last the nearest one holds. A
// sequence with keyframes is refused (one or the other). Every check is a
// capillary::Error prefixed with `name`, and the scene key where one is to blame
// ("colliders[0].mesh.keyframes[2].time", "….sequence.fps", "….file" for the pattern).
//
// Thread safety: const member functions only read; call them from any thread.
#pragma once

#include "capillary/core/scene.h"
#include "capillary/geometry/triangle_mesh.h"

#include <openvdb/math/Quat.h>
#include <openvdb/openvdb.h>

#include <string>
#include <vector>

namespace capillary {

class ColliderMotion {
public:
    // `name` prefixes error messages ("colliders[0].mesh"); files are read relative to
    // the working directory unless absolute (the scene loader resolves them first).
    ColliderMotion(const MeshSource& source, std::string name, const LoadMeshOptions& options = {});

    // The topology (triangles, sourceFace, check results) and the rest points (first
    // frame, or the mesh before any keyframe transform).
    const TriangleMesh& mesh() const;
    bool isStatic() const;  // a single mesh without keyframes

    std::vector<openvdb::Vec3d> pointsAt(double t) const;
    TriangleMesh meshAt(double t) const;

    // An upper bound on any point's speed during [t0, t1] (m/s, t0 ≤ t1; t0 = t1 the
    // speed at that instant): exact for sequences (the largest |Δx|/Δt of the frame
    // intervals overlapping [t0, t1]); for rigid keyframes the largest, over the keyframe
    // intervals overlapping it, of |ΔT|/Δt + |ω|·(largest distance of a point from the
    // rotation axis through the pivot) — |ω| and the axis are constant between keyframes
    // — exact for a pure translation or a pure rotation, at most their sum otherwise.
    // Surface points move as convex combinations of the mesh points, so the bound holds
    // for the whole surface.
    double maxPointSpeed(double t0, double t1) const;

private:
    struct Pose {  // a checked keyframe
        double time = 0;
        openvdb::Vec3d translation{0.0};
        openvdb::math::Quat<double> rotation = openvdb::math::Quat<double>::identity();
    };

    void loadSequence(const LoadMeshOptions& options);
    void loadKeyframes();
    std::vector<openvdb::Vec3d> sequencePointsAt(double t) const;
    std::vector<openvdb::Vec3d> rigidPointsAt(double t) const;

    std::string name_;
    TriangleMesh rest_;
    std::vector<std::vector<openvdb::Vec3d>> framePoints_;  // sequences: one per frame
    MeshSource source_;
    std::vector<Pose> poses_;  // rigid: one per keyframe
    openvdb::Vec3d pivot_{0.0};
    // Motion intervals (between frames or keyframes): knot times, and the speed bound of
    // each interval (knots_.size() − 1 of them).
    std::vector<double> knots_;
    std::vector<double> intervalSpeed_;
};

}  // namespace capillary
