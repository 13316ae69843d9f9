// capillary/levelset/curvature.h — the mean curvature of the fluid surface, the κ of the
// surface-tension boundary value p_Γ = σκ.
//
//   openvdb::FloatGrid::Ptr kappa = computeCurvature(geometry, phi, params);
//
// κ = ∇·(∇φ/|∇φ|) = κ1 + κ2 (1/m) at the cell centres within 2 voxels of φf = 0, by
// second-order central differences of φf (the numerator of OpenVDB's ISMeanCurvature over
// |∇φ|³, in double precision; OpenVDB's MeanCurvature operator returns (κ1 + κ2)/2). Sign:
// positive where the fluid is convex (κ = 2/R on a drop of radius R, φf < 0 inside), so
// that σκ is the pressure excess of the liquid side.
//
// Before the differences φf may be smoothed by `smoothingIterations` passes of OpenVDB's
// tools::Filter::mean (3³ box, not renormalised: κ = ∇·(∇φ/|∇φ|) does not need |∇φ| = 1):
// the particle SDF is bumpy at the particle spacing and second differences amplify the
// bumps. Each pass moves a convex surface inward by ~dx²/(3R), biasing κ up by ~1% per
// pass at R = 8 voxels. The default is 0 because on a running drop even one pass
// destabilises the flow (docs/surface-tension.md §2, "Why not central differences of φf");
// LevelSetFilter::gaussian, which
// renormalises, is not used because it reads an exact sphere's κ worse still.
//
// Then, with `fitRadius` r > 0 (the default, 2), κ at each cell is that of a paraboloid
// fitted by weighted least squares to the interface crossings — the points θ along the
// grid edges where φf changes sign, the pressure's interface points — within r voxels
// (a cube; squared tent weights), in the frame of the normal at the cell: the mean
// curvature of the surface at its point nearest the cell, the same for every cell beside
// it. Why not the differences: the particle surface is bumpy at the particle spacing,
// and the differences' κ, nonlinear in φ, turns those bumps into a bias well above 2/R on
// a resting drop (docs/surface-tension.md §2, "Why not central differences of φf"). A fit
// is linear in the crossings'
// heights, so the bumps average out and the spurious currents are several times lower
// (§2 there, "The paraboloid fit").
// A paraboloid is not a sphere: fitted alone, it misses the sphere's ρ⁴/(8R³) and reads κ
// high by O((r/R)²), about 2% at 8 voxels on spheres and cylinders, convex or concave —
// enough to set a 45° meniscus's pressure 2° of contact angle too wetting. So the fit is
// done twice: the second time the crossings' heights less the quartic
// (ρᵀHρ)(ρᵀH²ρ)/8 implied by the first fit's Hessian H (in the frame's u, v), exact to
// fourth order for spheres and cylinders. One pass, on the same normal matrix, suffices
// (a second changes κ by < 0.2%); docs/surface-tension.md §2, "The quartic refit", and
// docs/method-notes.md, "Surface tension". Near a domain wall the crossings are read from φf's mirror image, which is
// what the walls' symmetry means (fluid_sdf.h).
// The fit needs ≥ 10 crossings and a well-conditioned system (rcond ≥ 1e-8); where it
// has not (a thin sheet, a droplet of a few voxels) the differences stand. They stand
// too where the first fit's largest principal curvature times the stencil's reach
// (r + 1 voxels) is ≥ 1: a stream or droplet thinner than the reach is no height over
// its tangent plane there, and the quartic's series fails (a droplet of 1 voxel reads
// concave, which would hold a stream on the unwetted face of cases/face-pour); the
// differences read such shapes within −31%…+22% and always convex
// (tests/physics/test_curvature.cpp, ThinStreamsAndDropletsStayConvex). On an exact sphere
// of 8 voxels the fit's mean is within 1% of 2/R (asserted in the same file).
// The tent is squared because a flat one (weights down to ⅓ at r) lets a whole drop's
// surface roughen over 1000 substeps and its liquid volume grow; r = 1 finds too few
// crossings (κ noisier) and r = 3 smooths too much (the same roughening);
// docs/surface-tension.md §2, "The paraboloid fit" and "The quartic refit".
// |κ| is clamped to limit/dx. A voxel grid cannot represent a surface more curved than a
// sphere about one voxel in radius (κ = 2/dx, the default limit); larger values come from
// single particles and sheet edges where the SDF is not a distance at all, and left
// unbounded they produce accelerations σκ/(ρ dx) that the capillary time-step limit does
// not cover.
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>

namespace capillary {

struct CurvatureParams {
    int smoothingIterations = 0;
    double limit = 2.0;            // |κ| ≤ limit / dx
    int fitRadius = 2;             // voxels; 0 = central differences only
    double wallReachVoxels = 2.0;  // the ghosts' reach, R / dx (fluid_sdf.h): where κ⊥ is given
};

// κ (1/m) on the cells within 2 voxels of the surface (active there, background 0).
// Steps: smoothing of φf, the paraboloid fit (or central differences), clamp.
// With `wetting` and `acrossWalls`, also κ⊥ (1/m) into *acrossWalls: at the domain's cells
// within 2 voxels of the surface whose centres lie within (−1, wallReachVoxels + 1) voxels of a
// collider with a contact angle (the cells of every particle that gets a ghost), the
// surface's normal curvature in the direction across that wall — the wall normal's part
// in the surface's tangent plane, the direction perpendicular to the contact line — 0
// where the surface is within ~6° of parallel to the wall (a film). From the fitted
// paraboloid, or where the fit does not run (fitRadius 0, or too few crossings) from the
// central differences, carried to the surface, at the cells where their stencil stays
// within φf's band (|φf| < background − √2 dx: 1.59 voxels for the default 3). The
// ghost particles' shear reads it
// (levelset/fluid_sdf.h; 0 at the cells where it is not given).
openvdb::FloatGrid::Ptr computeCurvature(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                         const CurvatureParams& params,
                                         const SolidSet* wetting = nullptr,
                                         openvdb::FloatGrid::Ptr* acrossWalls = nullptr);

}  // namespace capillary
