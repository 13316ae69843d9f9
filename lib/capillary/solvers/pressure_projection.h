// capillary/solvers/pressure_projection.h — the variational pressure projection of
// Batty, Bertails & Bridson 2007 with a ghost-fluid free surface (Gibou et al. 2002).
//
//   PressureProjection::Result r = projectPressure(in, u);   // u becomes divergence-free
//
// Unknowns: p (Pa) at every fluid cell (FluidCellIndex gives the rows). For fluid cell i
// and each of its faces f (outward normal n_f, open fraction w_f, neighbour j):
//
//   (1)  Σ_f w_f/θ_f (p_i − p_j)  =  −(ρ dx/dt) Σ_f [ w_f u*_f·n_f + (1 − w_f) u_s,f·n_f ]
//
//   θ_f = 1 when j is fluid; when j is air, p_j is replaced by the interface value p_Γ
//   (surface tension, below) at the fraction θ_f = φ_i/(φ_i − φ_j) of the
//   way to j (clamped below by θ_min = 0.01 so that a barely wet cell cannot dominate the
//   matrix), and the known w_f p_Γ/θ_f moves to the right-hand side.
//   (1) is symmetric positive definite whenever the fluid touches air; a fluid with no
//   free surface anywhere gets the constant null space (pressure up to a constant).
//
// Surface tension (Wang, Mucha & Turk 2005; the talk §2): p_Γ = σ κ_Γ, with κ_Γ the
//   curvature interpolated linearly between the two cells' κ to the interface point,
//   κ_Γ = (1 − θ) κ_i + θ κ_j (θ unclamped here); a cell without κ (farther than
//   2 voxels from the surface) takes its neighbour's. The air is at p = 0, so a drop's
//   liquid sits at σκ = 2σ/R above it (Laplace). σ = 0 or no κ grid: p_Γ = 0.
//
// Then on every face with w_f > 0 and a fluid cell on at least one side:
//   (2)  u_f ← u*_f − (dt/(ρ dx)) (p_hi − p_lo)/θ_f        (hi = cell c, lo = c − e_a)
// Faces with w_f = 0 are left for the extrapolation stage (they take the solid's
// velocity there).
//
// The matrix is a PETSc MATAIJ on PETSC_COMM_WORLD; each rank assembles the rows of
// its ownership range. Simplification: every rank holds the whole simulation state
// (replicated), so the solution is gathered to all ranks for (2).
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/fluid_cell_index.h"
#include "capillary/grid/mac_velocity.h"
#include "capillary/solvers/linear_solve.h"

namespace capillary {

struct PressureInputs {
    const GridGeometry* geometry = nullptr;
    const openvdb::FloatGrid* phi = nullptr;  // fluid SDF φf
    const std::array<openvdb::FloatGrid::Ptr, 3>* faceWeights = nullptr;
    const SolidSet* solids = nullptr;
    const FluidCellIndex* cells = nullptr;
    double density = 1000;
    double dt = 0;
    // Target divergence D_c (1/s) per fluid cell, or null for D = 0. Equation (1) then
    // drives Σ_f flux/dx to D_c: its right-hand side is −(ρ dx/dt)(Σ_f flux − D_c dx).
    const openvdb::FloatGrid* targetDivergence = nullptr;
    double surfaceTension = 0;                      // σ (N/m)
    const openvdb::FloatGrid* curvature = nullptr;  // κ (1/m), levelset/curvature.h
    SolveOptions solve{"pressure_", 1e-8};
};

struct PressureResult {
    SolveResult solve;
    int64_t rows = 0;
    openvdb::FloatGrid::Ptr pressure;  // p at fluid cells (Pa), background 0
};

// θ_f for a fluid cell with value phiFluid < 0 and an air neighbour phiAir >= 0.
inline double ghostFraction(double phiFluid, double phiAir) {
    constexpr double thetaMin = 0.01;
    const double theta = phiFluid / (phiFluid - phiAir);
    return std::max(theta, thetaMin);
}

PressureResult projectPressure(const PressureInputs& in, MacVelocity& u);

// Discrete divergence Σ_f [w_f u_f·n_f + (1−w_f) u_s·n_f] / dx at every fluid cell (1/s),
// the quantity (1) drives to zero; returns the maximum magnitude over fluid cells.
double maxFluidDivergence(const PressureInputs& in, const MacVelocity& u);

}  // namespace capillary
