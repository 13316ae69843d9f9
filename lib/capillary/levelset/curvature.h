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
// LevelSetFilter::gaussian (width 1 voxel, renormalised after each pass): the particle
// SDF is bumpy at the particle spacing and second differences amplify the bumps. Each
// pass also moves the surface inward by about dx²/R (mean-curvature flow), so curvature
// read from a smoothed SDF is biased high by ~(dx/R)² per pass.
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
};

// κ (1/m) on the cells within 2 voxels of the surface (active there, background 0).
openvdb::FloatGrid::Ptr computeCurvature(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                         const CurvatureParams& params);

}  // namespace capillary
