// capillary/solvers/viscosity_solve.h — the implicit variational viscosity step of Batty
// & Bridson 2008 ("Accurate viscous free surfaces for buckling, coiling, and rotating
// liquids"), with a spatially varying viscosity μ(x).
//
//   ViscosityResult r = solveViscosity(in, u);   // u ← the viscous update of u*
//
// The new velocity u minimises
//
//   E(u) = ½ Σ_faces ρ V_f (u_f − u*_f)² + dt Σ_stress μ_s V_s |ε_s|² · m_s
//
// (every term times dx³): ε = ½(∇u + ∇uᵀ) is the strain rate, sampled where a MAC grid
// has it naturally — ε_aa = ∂u_a/∂x_a at cell centres, ε_bd = ½(∂u_b/∂x_d + ∂u_d/∂x_b)
// at the edges parallel to the third axis — with m_s = 1 at cell centres and 2 at edges
// (ε:ε counts each off-diagonal twice). V_f, V_s are the liquid fractions of the
// control volumes (control_volume_fractions.h). Setting ∂E/∂u = 0 is backward Euler for
// ρ ∂u/∂t = ∇·(2μ ε), and
//   * the free surface is traction-free by construction: stress samples in the air have
//     V_s = 0 and drop out (no boundary condition to impose, the paper's point);
//   * rigid motion has ε = 0 exactly, so the step never damps a rigid rotation;
//   * the system is SPD: A = ρ M + 2 dt Σ_s m_s μ_s V_s g_s g_sᵀ, with g_s the stencil of
//     sample s over the unknown faces.
//
// Unknowns: every face not in a solid (φs > 0 at its centre, not a domain wall) that
// has liquid (V_f > 0) or belongs to a stress sample with V_s > 0. Faces of the latter
// kind are air faces next to the surface: their mass is floored at V_min = 1e-3 so that
// A stays definite wherever they are (they take the value the strain wants there).
//
// No-slip solids: a difference (u_hi − u_lo)/dx across a solid face s (φs ≤ 0 there, or
// a domain wall) uses the ghost value that puts the solid's velocity on the solid
// surface, u_s + (u_fluid − u_s) φ_s/φ_fluid, so the difference becomes
// (u_fluid − u_s)/(θ dx) with θ = φ_fluid/(φ_fluid − φ_s) the fluid side's share
// (clamped below by θ_min = 0.02: the stiffness of a wall sample grows as 1/θ, and a
// face within a fiftieth of a voxel of the wall is effectively on it). The stress sample straddling the
// wall holds liquid over about θ·dx of its width (its control-volume fraction V, which
// leaves the solid out), so its shear work μ V (Δu/(θ dx))² is μ Δu²/(θ dx²); where θ is
// clamped, V is raised by θ_min/θ (to at most 1) to keep that work μ Δu²/(θ_min dx²).
// Otherwise a face a hundredth of a voxel from the wall would keep a hundredth of its
// drag and slide almost freely (cases/poiseuille puts the plates a few hundredths of a
// voxel past the cell-centre lattice at 16 cells across). φ here is the distance to the
// nearest solid or domain wall. This is second order for walls parallel to the grid
// planes (plane Poiseuille flow), and keeps A symmetric (the known u_s goes to the
// right-hand side). Solid faces themselves are not changed. Free-slip domain walls
// (domain.walls: free_slip, symmetry planes) mirror the tangential velocity instead:
// a difference across such a wall is zero (no shear), the normal velocity stays 0.
//
// μ(x) = fluid.viscosity × the roughness multiplier of the nearest collider whose band
// holds x (SolidSet::roughnessMultiplier), evaluated at each stress sample.
//
// Stage order (DESIGN stage 7): viscosity comes after gravity and before the pressure
// projection, so that the velocity handed to advection is divergence-free: the viscous
// step does not keep ∇·u = 0 (its free-surface stresses are not solenoidal) and the
// projection after it restores it. Batty & Bridson order the steps the same way.
//
// The matrix is a PETSc MATAIJ on PETSC_COMM_WORLD, option prefix `viscosity_`, solved
// by CG. The default preconditioner follows the system's stiffness, the viscous number
// r = ν_max dt/dx² (ν_max = μ × the largest roughness multiplier / ρ): Jacobi when
// r ≤ kJacobiUpTo = 100, where the system is close to its mass matrix and Jacobi is
// several times cheaper than BoomerAMG; BoomerAMG above, where Jacobi may not converge
// (a stiff μ = 1000 Pa·s column). `-viscosity_pc_type` overrides either way; the
// timings are in docs/performance.md. Rows are ordered voxel by voxel
// (u, v, w of one voxel consecutive), leaf by leaf.
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/mac_velocity.h"
#include "capillary/solvers/linear_solve.h"

namespace capillary {

struct ViscosityInputs {
    const GridGeometry* geometry = nullptr;
    const openvdb::FloatGrid* phi = nullptr;  // fluid SDF φf
    const SolidSet* solids = nullptr;
    const openvdb::MaskGrid* band = nullptr;  // where u has values
    double density = 1000;                    // kg/m³
    double viscosity = 0;                     // μ (Pa·s) before roughness
    double dt = 0;
    WallSlip walls = WallSlip::NoSlip;       // the domain walls' condition
    SolveOptions solve{"viscosity_", 1e-6};  // defaultPc chosen by stiffness (above)
};

struct ViscosityResult {
    SolveResult solve;
    int64_t rows = 0;
};

ViscosityResult solveViscosity(const ViscosityInputs& in, MacVelocity& u);

}  // namespace capillary
