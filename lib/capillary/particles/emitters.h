// capillary/particles/emitters.h — sources of liquid (`fluid.emitters`): a scene that pours.
//
//   Emitters emitters(scene.fluid.emitters, geometry, scene.solver.particlesPerCell);
//   EmitCounts n = emitters.emit(t, t + dt, solids, step, particles);   // after reseeding
//
// Model: emitter e adds liquid volume at rate Q_e (m³/s) while t is in [start, end]. Over
// a substep [t0, t1] it owes Q_e·|[t0, t1] ∩ [start, end]| of volume, i.e. that divided by
// the particle volume dx³/particles_per_cell in particles; the whole number of them is
// emitted and the fraction is carried to the next substep, so that after any time the
// emitted volume is Q_e·(emitting time) minus less than one particle. (Computed as the
// whole particles owed over [start, min(t1, end)] less those already emitted, which
// assumes the substeps follow one another from t = 0, as Simulation calls it.)
// Each particle is placed at a uniformly random point of the emitter's shape (rejection
// sampling in its bounding box, clipped to the domain) that is inside the domain (by
// 0.05·dx, as advection keeps particles) and outside every collider (φs > 0.05·dx, the
// push-out margin of advection), with the emitter's velocity and a zero APIC affine
// matrix. Random numbers are a hash of (step, emitter, draw): the same for any thread
// count. The emitted particles are appended to `particles`.
//
// Simplifications:
// - The emitter is a volume source, not an inflow boundary: its particles appear where
//   the shape is, whatever is already there. Where liquid already fills the shape (a
//   submerged emitter, or one emitting faster than its liquid leaves, rate > |v|·area)
//   the particle density rises, and the pressure solve's density correction
//   (solver.density_correction) pushes the excess out over a few substeps; the grid
//   velocity is not imposed inside the shape.
// - Positions are uniformly random, not stratified: the new liquid's particle spacing is
//   uneven until the density correction evens it out.
// - A new particle's first advection (the next substep's stage 2) uses the grid velocity
//   of the previous substep at its position (zero where no liquid was near), not its own
//   velocity; from the next particle→grid transfer on it carries its velocity.
// - Particles are placed against φs of the colliders at t1 (mesh colliders: their band,
//   which the simulation builds over every emitter that has not ended). If no point of
//   the shape is free (covered by a collider), the particles that found no place after
//   100 draws each are dropped and counted in EmitCounts::dropped (not carried over).
#pragma once

#include "capillary/core/scene.h"
#include "capillary/geometry/solid_set.h"
#include "capillary/grid/grid_geometry.h"
#include "capillary/particles/particles.h"

#include <vector>

namespace capillary {

struct EmitCounts {
    size_t added = 0;    // particles appended
    size_t dropped = 0;  // owed but found no free point in the shape
};

class Emitters {
public:
    Emitters() = default;
    Emitters(const std::vector<FluidEmitter>& emitters, const GridGeometry& geometry,
             int particlesPerCell);

    bool empty() const { return emitters_.empty(); }
    size_t size() const { return emitters_.size(); }
    double particleVolume() const { return particleVolume_; }  // dx³ / particles_per_cell

    // Emits what the emitters owe over [t0, t1] (see the header), appending to `particles`.
    EmitCounts emit(double t0, double t1, const SolidSet& solids, uint64_t step,
                    Particles& particles);

    // Whether emitter i still has something to emit at or after time t (t < end).
    bool activeAfter(size_t i, double t) const { return t < emitters_[i].end; }
    // The cells of emitter i's bounding box, clipped to the domain: a, b inclusive.
    // False when the box misses the domain.
    bool cellBounds(size_t i, openvdb::Coord* a, openvdb::Coord* b) const;

private:
    GridGeometry geometry_;
    std::vector<FluidEmitter> emitters_;
    std::vector<size_t> done_;  // particles emitted (or dropped) so far, per emitter
    double particleVolume_ = 0;
};

}  // namespace capillary
