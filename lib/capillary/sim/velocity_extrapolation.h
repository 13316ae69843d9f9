// capillary/sim/velocity_extrapolation.h — fill faces the pressure solve did not
// reach, so that advection and grid→particle transfer see a sensible field near the
// surface and in the solids.
//
//   extrapolateVelocity(geometry, solids, weights, cells, layers, u);
//
// 1. Valid faces: open (w_f > 0) with a fluid cell on at least one side.
// 2. For layer = 1..layers: every invalid face with a valid 6-neighbour (same
//    component) takes the mean of what those neighbours offer and becomes valid
//    (breadth-first, Bridson 2015 §4.4). In the first layer — the faces that particles
//    just beyond φf = 0 sample — a neighbour with a valid face behind it offers the
//    linear extrapolation 2u₁ − u₂, so a linear field (rigid rotation, shear) is
//    continued exactly (plain averaging would cost a spinning free ball part of its APIC
//    angular momentum, tests/physics/test_angular_momentum.cpp); later layers average
//    (stable).
//    Faces never reached are set to 0. A domain wall stands for a plane of symmetry:
//    the faces on it of the component normal to it are valid beside a fluid cell and
//    filled elsewhere with 0, the value the mirrored fluid gives them, so that the faces
//    beside a wall are continued as they would be with the mirror image beyond it
//    (without the fill the wall faces would take their inside neighbours' mean and pass
//    it on, and an octant drop's surface faces would differ from the whole drop's;
//    tests/physics/test_symmetry_planes.cpp).
// 3. Solid constraint: on faces inside a solid (w_f = 0) and on domain walls, the normal
//    part of the velocity relative to the solid is removed,
//        u ← u − ((u − u_s)·n) n,
//    so the fluid can slide along a solid but not enter it (n the solid normal; on a
//    wall face n = e_a, so u_a = u_s,a = 0). Within 1.5 voxels of the solid's surface u
//    is first read at the face's mirror image x − 2φs n in the fluid: the free-slip
//    ghost, whose tangential part has no normal gradient at the wall (zero shear
//    stress), in place of step 2's linear continuation 2u₁ − u₂ — a shear continued
//    into a wall, which at a concave edge (floor and wall) grows from transfer to
//    transfer (a puddle in a translating tray drifts relative to it; docs/method-notes.md,
//    "Solid faces: the free-slip ghost"). (Simplified: the image's
//    velocity is taken whole, not relative to the solid there, so a rotating solid's
//    ω × 2φs n between face and image is not corrected — at most 3 voxels × ω.)
//    With `noSlip` (a viscous fluid)
//    the faces inside a solid take the solid's velocity whole, u ← u_s, so that
//    grid→particle transfer and advection near the solid see the no-slip wall the
//    viscosity step imposed, not an inviscid slip velocity.
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/fluid_cell_index.h"
#include "capillary/grid/mac_velocity.h"

namespace capillary {

// After particle→grid: faces that no particle reached (mass 0) take the breadth-first
// mean of their neighbours (step 2 above, with "valid" = mass > 0), so that the
// pressure solve never sees a spurious u = 0 inside the fluid region (cells with
// φf < 0 but no particles, e.g. a thin layer beyond the outermost particles).
void fillEmptyFaces(const GridGeometry& g, const MacVelocity& mass, int layers, MacVelocity& u);

void extrapolateVelocity(const GridGeometry& g, const SolidSet& solids,
                         const std::array<openvdb::FloatGrid::Ptr, 3>& faceWeights,
                         const FluidCellIndex& cells, int layers, bool noSlip, MacVelocity& u);

}  // namespace capillary
