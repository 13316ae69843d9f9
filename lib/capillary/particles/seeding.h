// capillary/particles/seeding.h — particles in the fluid bodies, and reseeding.
//
// Seeding: every cell that may overlap a body gets `particlesPerCell` candidates,
// stratified on a k×k×k sub-lattice with jitter when particlesPerCell = k³ (8 → 2×2×2),
// uniform otherwise; a candidate is kept when it is inside the body, inside the domain
// and outside every solid; where bodies overlap, it belongs to the first of them. A
// body's velocity is v + ω × (x − centre).
// The candidates fill the body inset by `inset` = (r − s/2)·dx (seedingInset) from its
// free surfaces: the averaged-sphere fluid surface lies r (solver.particle_radius) beyond
// the outermost particle centres, which sit s/2 inside the body (s the particle spacing,
// dx/∛particlesPerCell). Inset, the surface starts on the body's; seeding the full body
// would put it about 0.7 voxel outside at r = 1 (a drop too large, its Laplace pressure
// and Rayleigh period off; docs/method-notes.md, "Seeding inset and the two volume
// readings"). Box faces on the domain
// walls or against a collider are not inset.
//
// Reseeding (after grid→particle): a cell whose centre lies at least `depth` inside the
// fluid and that holds fewer than `minPerCell` particles gets new ones up to
// `particlesPerCell`, carrying the grid velocity (and, for APIC, its gradient).
// A cell holding more than `maxPerCell` keeps its first `maxPerCell` (in sorted order)
// and passes each particle past them to the emptiest of its 26 neighbours in the domain
// that lies at least as deep in the liquid (φf at its centre no higher than the crowded
// cell's) and holds fewer than `maxPerCell`, at a sample point there at least 0.05 voxel
// outside the solids, carrying the grid velocity there; with no such neighbour the
// particle stays, and the cell holds more than `maxPerCell`. No particle is deleted:
// equal-mass particles are the liquid's mass, and thinning crowded cells would delete it
// where the density correction does not reach (beside solids and in sheets under 3
// voxels thick, e.g. a fast blade through a wetting drop or a pour; docs/method-notes.md,
// "Crowded cells pass their excess on"). Never towards the surface: particles moved into
// the empty outer cells (φf just below 0, the surface lying r beyond the particles) raise
// bumps whose capillary kick pumps a relaxing cube's kinetic energy
// (tests/physics/test_drop_stability.cpp).
// Random numbers come from a hash of (cell, step), so reseeding is the same for any
// number of threads.
#pragma once

#include "capillary/core/scene.h"
#include "capillary/geometry/solid_set.h"
#include "capillary/grid/mac_velocity.h"
#include "capillary/particles/particle_bins.h"

namespace capillary {

// Unit-interval random numbers from a counter-based hash (splitmix64).
inline double hashUniform(uint64_t key, uint64_t n) {
    uint64_t z = key * 0x9E3779B97F4A7C15ull + n * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * (1.0 / 9007199254740992.0);
}

// The i-th of `perCell` sample points in cell c, in index space (see the header).
openvdb::Vec3d samplePointInCell(const openvdb::Coord& c, int i, int perCell, uint64_t seed);

double seedingInset(double particleRadiusVoxels, int particlesPerCell, double dx);

void seedBodies(const GridGeometry& g, const std::vector<FluidBody>& bodies, const SolidSet& solids,
                int particlesPerCell, double inset, Particles& particles);

struct ReseedCounts {
    size_t added = 0, relocated = 0;
};

ReseedCounts reseedParticles(const GridGeometry& g, const ParticleBins& bins,
                             const openvdb::FloatGrid& phi, const openvdb::MaskGrid& band,
                             const MacVelocity& u, WallGhost walls, const SolidSet& solids,
                             Transfer transfer, int particlesPerCell, int minPerCell,
                             int maxPerCell, double depth, uint64_t step, Particles& particles);

}  // namespace capillary
