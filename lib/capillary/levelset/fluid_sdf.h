// capillary/levelset/fluid_sdf.h — the fluid's signed distance φf rebuilt from particles.
//
//   openvdb::FloatGrid::Ptr phi = buildFluidSdf(geometry, particles, params);
//
// 1. Zhu & Bridson 2005 averaged spheres (OpenVDB points::rasterizeSmoothSpheres):
//      x̄(x) = Σ k(|x−x_p|/R) x_p / Σ k,   φ(x) = |x − x̄(x)| − r,   k(s) = max(0, 1−s²)³
//    with particle radius r and search radius R (scene: solver.particle_radius and
//    solver.particle_search_radius, in voxels).
// 2. Redistancing by fast sweeping (tools::sdfToSdf) so that |∇φ| = 1 in the band, which
//    the ghost-fluid θ fractions (and, later, curvature) rely on.
// 3. The band grown outward to `halfWidth` (tools::dilateSdf): the averaged spheres reach
//    only about R − r beyond the outermost particles, and the cells past that read the
//    background, which step 2 sets to the largest distance it found; the curvature's
//    stencils reach 3 voxels and need true distances there.
// Domain walls are planes of symmetry: particles within max(R, halfWidth) voxels of
// a wall are mirrored across it for step 1 (corners by every combination), so the surface
// meets a wall at 90° instead of curling away from it where no particles are beyond, and
// the images' own outer edge lies beyond the band of every cell inside (a mirror only R
// deep would put a false surface about 2 voxels beyond the wall and make the wall layer's
// deep cells read too shallow). Without the mirror a resting pool's surface sags at the
// walls and drives a steady flow towards them (docs/method-notes.md, "Domain walls as
// exact planes of symmetry").
// Colliders with a contact angle (`wettable`, may be null): particles within R of such
// a solid get a ghost image beyond its surface, so that the averaged-sphere surface
// continues through the wall instead of rounding off. A plain mirror (x − 2 φs n) makes
// the surface meet the wall at 90° whatever θ; the image is therefore also sheared
// along the wall by 2 φs cot θ towards the dry side (t, the tangential gradient of the
// `previous` substep's φf where it is clear, |∇t φf| > ½): an interface line meeting
// the wall at θ maps onto its own straight continuation. Without it the averaged-sphere
// surface rounds off at the wall (no particles beyond it) and the rounded foot reads as
// a hydrophobic angle: a θ = 90° hemisphere recedes towards 130° within milliseconds
// (docs/method-notes.md, "Ghost particles beyond a wetting wall"). Colliders without a contact
// angle are not mirrored (the hydrophobic default of the SIGGRAPH talk, README).
// The mirror-and-shear continues the particle *cloud* straight at the shear's angle, and
// the averaged-sphere surface lies a distance δ outside the cloud. Flat, both meet the
// wall at the same angle; curved, they do not: a circle whose centre is D from the wall
// meets it at cos θ = D/R, the cloud's concentric circle at D/(R + δ) on a concave
// surface. Sheared at θ itself, the menisci in a slot 10 cells across settle several
// degrees too wetting (docs/validation.md). So the ghosts are sheared for θ_g with
// cos θ_g = cos θ / (1 − κ⊥ δ), κ⊥ the surface's normal curvature across the wall
// (positive convex; `previousAcrossWalls`, the last substep's fit, levelset/curvature.h),
// κ⊥δ clamped to ±½; δ = fluid.contact_extrapolation.ghost_offset (voxels). δ is
// calibrated, not derived: δ = ½ (the default) is the value that puts the slot's menisci
// (tests/physics/test_slot_meniscus.cpp) near 30°, 45° and 60° for the default particle
// radius (1 voxel) and stage 4 written back into the solid only (docs/validation.md).
// A simplification: κ⊥ is the previous substep's, read at the particle's cell (the
// paraboloid fit's, or the central differences' where the fit does not run).
// The result is a level set (GRID_LEVEL_SET, negative inside, world units) whose narrow
// band is `halfWidth` voxels on each side; farther inside, values are −background.
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/grid_geometry.h"
#include "capillary/particles/particles.h"

#include <openvdb/openvdb.h>

namespace capillary {

struct FluidSdfParams {
    double radiusVoxels = 1.0;        // r / dx
    double searchRadiusVoxels = 2.0;  // R / dx
    int halfWidth = 3;                // narrow-band half width in voxels
    double ghostOffsetVoxels = 0.5;   // δ / dx: the ghosts' shear for a curved surface (header)
};

openvdb::FloatGrid::Ptr buildFluidSdf(const GridGeometry& g, const Particles& particles,
                                      const FluidSdfParams& params,
                                      const SolidSet* wettable = nullptr,
                                      const openvdb::FloatGrid* previous = nullptr,
                                      const openvdb::FloatGrid* previousAcrossWalls = nullptr);

// Points grid holding the particles' positions (and velocity as attribute "v" when
// `withVelocity`), on the simulation transform: used for rasterization and output.
openvdb::points::PointDataGrid::Ptr makePointDataGrid(const GridGeometry& g,
                                                      const Particles& particles,
                                                      bool withVelocity);

}  // namespace capillary
