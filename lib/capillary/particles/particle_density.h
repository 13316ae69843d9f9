// capillary/particles/particle_density.h — keep the particles evenly spread.
//
// FLIP particles move in a field that is divergence-free on the MAC grid but not
// pointwise (trilinear interpolation), so over many substeps they drift apart in some
// places and crowd in others; a particle-defined surface then gains or loses volume
// (without a correction a dam break's grows markedly within seconds).
// Following the particle-density correction of Kugelstadt et al. 2019 (and Houdini's
// "preserve volume"), the pressure solve is given a target divergence
//
//   D_c = (β / dt) · clamp(n_c / n_0 − 1, −1, 1)
//
// in fluid cells at least 1.5 voxels from the surface and the solids (so that every face
// kernel lies in the fluid), where n_c is the particle
// weight of the cell (mean trilinear mass of its six faces), n_0 = particles_per_cell
// and β = solver.density_correction the fraction of the error removed per substep:
// crowded cells expand, sparse cells contract. β = 0 switches it off. Beside a domain
// wall the kernels are whole too: the particles' mirror images fill them
// (particles/transfers.h), so the wall cells are counted like any other (without the
// images their kernels would read low and sink a resting pool; docs/method-notes.md,
// "Domain walls as exact planes of symmetry").
#pragma once

#include "capillary/geometry/solid_set.h"
#include "capillary/grid/grid_geometry.h"
#include "capillary/grid/mac_velocity.h"

namespace capillary {

// The target-divergence grid (1/s) on the band, or nullptr when beta = 0.
openvdb::FloatGrid::Ptr densityCorrectionDivergence(const GridGeometry& g,
                                                    const openvdb::FloatGrid& phi,
                                                    const MacVelocity& mass,
                                                    const openvdb::MaskGrid& band,
                                                    const SolidSet& solids, double particlesPerCell,
                                                    double beta, double dt);

}  // namespace capillary
