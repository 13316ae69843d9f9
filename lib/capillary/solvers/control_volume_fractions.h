// capillary/solvers/control_volume_fractions.h — how much liquid each control volume of
// the variational viscosity holds (Batty & Bridson 2008, §4).
//
//   ControlVolumeFractions V = ControlVolumeFractions::compute(g, phi, solids, region);
//   float Vf = V.face[a] at voxel c;   // the face storing u_a at c (index c − ½e_a)
//   float Vc = V.cell at voxel c;      // cell centre c: τ_aa
//   float Ve = V.edge[a] at voxel c;   // the edge parallel to axis a at c − ½(e_b + e_d)
//                                      //   (b, d the other two axes): τ_bd
//
// Each control volume is the dx-cube centred on its sample point. Its liquid fraction is
// the part that is inside the liquid and outside every solid and the domain walls: the
// mean over 2×2×2 sub-cubes (side dx/2, centres at ±dx/4) of clamp(½ − ψ/(dx/2), 0, 1)
// with ψ = max(φf, −φs), φs the distance to the nearest solid or wall — the fraction of a
// sub-cube below a face-parallel plane at signed distance ψ from its centre: exact for
// surfaces parallel to the grid planes, close otherwise (Batty & Bridson supersample the
// same way).
//
// Leaving the solid out matters at no-slip walls: a stress sample straddling the wall
// measures the shear over the liquid part of its volume only, θ·dx, while the ghost
// difference of the viscosity solve spans the same θ·dx; the energy μ V (Δu/(θ dx))²
// with V = θ is then the exact wall shear work μ Δu²/(θ dx²). Counting the solid part as
// liquid makes the wall drag 1/θ times too strong (plane Poiseuille flow with the plates
// off the face lattice runs slow; tests/physics/test_viscosity.cpp, PlanePoiseuilleProfile).
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/grid_geometry.h"

#include <openvdb/openvdb.h>

#include <array>

namespace capillary {

struct ControlVolumeFractions {
    std::array<openvdb::FloatGrid::Ptr, 3> face;
    openvdb::FloatGrid::Ptr cell;
    std::array<openvdb::FloatGrid::Ptr, 3> edge;

    // Fractions at every voxel of `region` (background 0 elsewhere).
    static ControlVolumeFractions compute(const GridGeometry& g, const openvdb::FloatGrid& phi,
                                          const SolidSet& solids, const openvdb::MaskGrid& region);
};

// Index-space offset from voxel c of its edge a (c − ½(e_b + e_d)).
inline openvdb::Vec3d edgeOffset(int a) {
    openvdb::Vec3d o(-0.5);
    o[a] = 0.0;
    return o;
}

}  // namespace capillary
