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
// pass at R = 8 voxels. Measured on a running drop it destabilises the flow (the volume
// grew 80% in 540 substeps with one pass), so the default is 0; LevelSetFilter::gaussian,
// which renormalises, was worse (17% error on an exact sphere).
//
// Then, with `averagingRadius` r > 0, κ is averaged over the nearby surface: every cell
// takes the tent-weighted mean of the interface values κ_Γ (the pressure's interpolation,
// pressure_projection.h) on the grid edges φf crosses within r voxels. On an exact sphere
// this gives 2/R within 0.34% (R = 8 voxels); on a particle drop it cuts the scatter of κ
// from ~50% to ~13% (r = 1) and the spurious currents ~4×, but freezes the seeded
// particle surface, whose mean curvature is off by ~5% (docs/surface-tension.md), so
// the default is off.
//
// |κ| is clamped to limit/dx. A voxel grid cannot represent a surface more curved than a
// sphere about one voxel in radius (κ = 2/dx, the default limit); larger values come from
// single particles and sheet edges where the SDF is not a distance at all, and left
// unbounded they produce accelerations σκ/(ρ dx) that the capillary time-step limit does
// not cover.
#pragma once

#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>

namespace capillary {

struct CurvatureParams {
    int smoothingIterations = 0;
    double limit = 2.0;  // |κ| ≤ limit / dx
    int averagingRadius = 0;  // voxels; 0 = off
};

// κ (1/m) on the cells within 2 voxels of the surface (active there, background 0).
// Steps: smoothing of φf, central differences, clamp, surface averaging.
openvdb::FloatGrid::Ptr computeCurvature(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                         const CurvatureParams& params);

}  // namespace capillary
