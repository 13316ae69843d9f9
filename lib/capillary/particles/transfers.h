// capillary/particles/transfers.h — particle↔grid transfers on the MAC grid.
//
// Particle→grid (gather per face f, trilinear weights w_fp, equal particle masses):
//   APIC (Jiang et al. 2015):  u_f = Σ_p w_fp (v_p,a + C_p[a]·(x_f − x_p)) / Σ_p w_fp
//   FLIP/PIC:                  u_f = Σ_p w_fp v_p,a / Σ_p w_fp
// Faces with Σ_p w_fp = 0 get u_f = 0 and mass 0 (they are filled by extrapolation).
// Across a domain wall the gather adds each particle's mirror image, whose velocity is
// the wall's ghost (grid/mac_velocity.h: the normal part reversed, and for no slip the
// tangential part too; C_p reflected alike), so that a face's kernel is never cut by a
// wall: beside it the mass reads what it reads inside (particles/particle_density.h)
// and the walls are the symmetry planes the fluid SDF makes them.
//
// Grid→particle:
//   APIC:  v_p = u(x_p),  C_p[a] = Σ_f u_f ∇w_fp   (exact for trilinear weights)
//   FLIP:  v_p = r·(v_p + u(x_p) − u_old(x_p)) + (1 − r)·u(x_p),   r = solver.flip_ratio
//          (r = 0 is PIC; C_p stays zero)
//
// The gather visits the particles of the 2×3×3 cells around a face in sorted order
// (ParticleBins), so the result is independent of the thread count.
#pragma once

#include "capillary/core/scene.h"
#include "capillary/grid/mac_velocity.h"
#include "capillary/particles/particle_bins.h"

namespace capillary {

// Fills u (all faces of its topology) and `mass` (Σ_p w_fp per face, same topology).
void particlesToGrid(const GridGeometry& g, const Particles& particles, const ParticleBins& bins,
                     WallGhost walls, Transfer transfer, MacVelocity& u, MacVelocity& mass);

// `walls`: how the velocity continues past the domain walls (grid/mac_velocity.h).
void gridToParticles(const GridGeometry& g, const MacVelocity& uNew, const MacVelocity& uOld,
                     WallGhost walls, Transfer transfer, double flipRatio, Particles& particles);

}  // namespace capillary
