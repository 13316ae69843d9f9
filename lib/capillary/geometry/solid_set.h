// capillary/geometry/solid_set.h — all solids of a scene as one signed distance φs and
// one solid velocity field.
//
//   SolidSet solids(scene.colliders, geometry);   // reads and checks the mesh files
//   solids.moveTo(t, t + dt, band);               // stage 1: meshes at t + dt, near `band`
//   double phi = solids.phi(x);                   // min over colliders, < 0 inside a solid
//   openvdb::Vec3d us = solids.velocity(x);       // the nearest solid's velocity at x (m/s)
//
// Analytic colliders (box, sphere, half-space) are exact and static. Mesh colliders
// (geometry/collider_motion.h: static, sequences, rigid keyframes) live on the
// simulation grid: at each collider update the mesh is moved to t1, its signed distance
// is rebuilt in a narrow band around the fluid's band only (MeshSdf::buildBand with
// `where`), and the solid velocity on the same voxels is the forward difference
// (x(t1) − x(t0)) / (t1 − t0) of each voxel's closest surface point, moved with its
// triangle (barycentric) — so that after advection fluid and solid agree (the talk §3).
// phi() and velocity() of a mesh collider are trilinear samples of those grids (voxel
// centres = cell centres); outside the band they read ±band width and zero.
// A static mesh's band is reused while the fluid stays within the region it was built
// for (plus a leaf of margin), and rebuilt over the union when the fluid leaves it.
// The band is bandVoxels(collider) wide on each side: what the stages read through the
// solid (face fractions one voxel deep, the ghost velocities of faces next to fluid, the
// roughness band) plus a voxel of margin.
//
// The domain walls are not part of φs: they are handled exactly on the MAC faces
// (GridGeometry::isWallFace), which is both cheaper and sharper.
#pragma once

#include "capillary/core/scene.h"
#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>

#include <memory>
#include <vector>

namespace capillary {

class SolidSet {
public:
    SolidSet();
    SolidSet(const std::vector<Collider>& colliders, const GridGeometry& geometry);
    ~SolidSet();
    SolidSet(SolidSet&&) noexcept;
    SolidSet& operator=(SolidSet&&) noexcept;

    bool empty() const { return solids_.empty(); }
    bool hasMeshes() const;

    // Stage 1: mesh colliders at t1 with velocities over [t0, t1], built near `where`
    // (a mask on the simulation grid). Analytic colliders do not change.
    void moveTo(double t0, double t1, const openvdb::MaskGrid& where);
    // The largest speed of any solid surface point during [t0, t1] (m/s), for the CFL.
    double maxSpeed(double t0, double t1) const;

    double phi(const openvdb::Vec3d& x) const;
    // Outward normal of the nearest solid at x (central differences of step h).
    openvdb::Vec3d normal(const openvdb::Vec3d& x, double h) const;
    openvdb::Vec3d velocity(const openvdb::Vec3d& x) const;
    // The viscosity multiplier of skin roughness at x: that of the nearest collider
    // whose band (roughness.band_voxels · dx outside its surface, and all of its inside)
    // holds x; 1 where no band does.
    double roughnessMultiplier(const openvdb::Vec3d& x, double dx) const;
    double maxRoughnessMultiplier() const;
    // The contact angle (radians) of the collider nearest x (smallest φ) at the surface
    // point nearest x, NaN when that collider has none (geometry/wetting.h: regions and
    // vertex values; a mesh's are trilinear samples of its band's contact-angle field);
    // and whether any collider has one.
    double contactAngle(const openvdb::Vec3d& x) const;
    bool hasContactAngles() const;

    // A mesh collider's current band (for output and tests); null for analytic ones.
    openvdb::FloatGrid::ConstPtr meshPhi(size_t collider) const;
    openvdb::Vec3fGrid::ConstPtr meshVelocity(size_t collider) const;

private:
    struct Solid;
    void moveStatic(Solid& s, const openvdb::MaskGrid& where);
    double phiOf(const Solid& s, const openvdb::Vec3d& x) const;
    const Solid* nearest(const openvdb::Vec3d& x, double* phi) const;

    GridGeometry geometry_;
    std::vector<std::unique_ptr<Solid>> solids_;
};

}  // namespace capillary
