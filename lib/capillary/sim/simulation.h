// capillary/sim/simulation.h — the state of a run and one substep as DESIGN's stages.
//
//   Simulation sim(scene);
//   while (sim.time() < end) {
//       TimeStep ts = sim.nextTimeStep(timeToFrame);
//       SubstepStats s = sim.substep(ts);
//   }
#pragma once

#include "capillary/core/scene.h"
#include "capillary/core/stage_timer.h"
#include "capillary/geometry/solid_set.h"
#include "capillary/grid/fluid_cell_index.h"
#include "capillary/grid/grid_geometry.h"
#include "capillary/grid/mac_velocity.h"
#include "capillary/levelset/fluid_sdf.h"
#include "capillary/particles/emitters.h"
#include "capillary/particles/particle_bins.h"
#include "capillary/particles/particles.h"
#include "capillary/sim/time_step.h"
#include "capillary/solvers/pressure_projection.h"
#include "capillary/solvers/viscosity_solve.h"

#include <memory>
#include <optional>

namespace capillary {

struct SubstepStats {
    int64_t step = 0;
    double time = 0, dt = 0;
    StepLimit limit = StepLimit::Cfl;
    size_t particles = 0;
    int64_t fluidCells = 0;
    double volume = 0;         // m³, inside φf (see Simulation::fluidVolume)
    double liquidVolume = 0;   // m³, the particles' region (Simulation::liquidVolume)
    int64_t bandVoxels = 0;    // active voxels of the band the substep worked on
    double kineticEnergy = 0;  // J, Σ ½ m_p |v_p|²
    double maxSpeed = 0;       // m/s over particles
    int pressureIterations = 0;
    double pressureResidual = 0;
    int viscosityIterations = 0;                  // 0 when the scene has no viscosity
    size_t reseedAdded = 0, reseedRelocated = 0;  // reseeding (particles/seeding.h)
    size_t emitted = 0;  // particles added by fluid.emitters (particles/emitters.h)
    StageTimes seconds;
};

class Simulation {
public:
    explicit Simulation(const Scene& scene);
    // Starting from the given particles instead of seeding the scene's fluid bodies (a
    // restart, or a state built by hand as the symmetry tests do); the colliders, time
    // 0 and the initial projection as above.
    Simulation(const Scene& scene, std::optional<Particles> initial);

    TimeStep nextTimeStep(double timeToFrame) const;
    SubstepStats substep(const TimeStep& ts);

    double time() const { return time_; }
    int64_t step() const { return step_; }
    const Scene& scene() const { return scene_; }
    const GridGeometry& geometry() const { return geometry_; }
    const Particles& particles() const { return particles_; }
    Particles& particles() { return particles_; }
    const SolidSet& solids() const { return solids_; }
    // φf from the particles (stage 3): the liquid's own surface (volume, reseeding, output).
    const openvdb::FloatGrid& fluidSdf() const { return *phi_; }
    // φf continued into the solids by their contact angles (stage 4): what the curvature,
    // viscosity and pressure read. The same grid as fluidSdf() when no collider has one.
    const openvdb::FloatGrid& wettedFluidSdf() const { return *phiWetted_; }
    // κ (1/m) near the surface, null when the scene has no surface tension.
    const openvdb::FloatGrid* curvature() const { return kappa_.get(); }
    // κ⊥ (1/m) beside the colliders with a contact angle, which the next substep's ghost
    // particles read (levelset/curvature.h); null without them or with ghost_offset 0.
    const openvdb::FloatGrid* curvatureAcrossWalls() const { return kappaAcrossWalls_.get(); }
    // p (Pa) at the fluid cells from the last pressure solve.
    const openvdb::FloatGrid& pressure() const { return *pressure_; }
    const MacVelocity& velocity() const { return u_; }
    const FluidCellIndex& fluidCells() const { return *cells_; }
    double lastDt() const { return lastDt_; }
    // The pressure system's inputs of the last substep (band, φf, face weights, fluid
    // cells, density, rtol) for time step dt, without a target divergence: what the
    // pressure stage solves, for tests and benchmarks to solve again.
    PressureInputs pressureInputs(double dt) const;
    // The viscosity system's inputs (φf, solids, band, μ, rtol) for time step dt.
    ViscosityInputs viscosityInputs(double dt) const;

    // Σ clamp(½ − φf/dx, 0, 1) dx³ over domain cells (outside the solids when colliders
    // have contact angles: φf is mirrored into those, levelset/fluid_sdf.h): the volume
    // inside the level set, the surface a renderer shows.
    double fluidVolume() const;
    // The same for {φf < −inset}, inset = the seeding inset (r − s/2)·dx: the region the
    // particles fill. The averaged-sphere surface lies `inset` beyond it, so the level
    // set's volume is this plus (free-surface area) × inset and changes with the area
    // while the liquid does not (a spreading dam break gains, a cube rounding to a ball
    // loses); this is the liquid's volume (the seeded body minus that layer at t = 0).
    double liquidVolume() const;
    double maxParticleSpeed() const;
    double kineticEnergy() const;  // Σ ½ (ρ dx³ / particles_per_cell) |v|²

private:
    // Both volumes above (m³) in one pass over the band.
    struct Volumes {
        double levelSet = 0, liquid = 0;
    };
    Volumes volumes() const;
    // The stages, in order.
    void updateColliders(double dt);
    void advectParticles(double dt);
    void buildFluidSdf();
    void extrapolateContactAngle();
    void computeCurvature();
    void particlesToGrid(double dt);
    void solveViscosity(double dt, SubstepStats& stats);
    void solvePressure(double dt, SubstepStats& stats);
    void extrapolateVelocity();
    void gridToParticles(double dt, SubstepStats& stats);

    // The domain walls' ghost for sampling u: no slip only where viscosity makes the
    // walls' condition matter (core/scene.h, domain.walls); an inviscid fluid slips.
    WallGhost wallGhost() const;
    void buildBand();
    openvdb::MaskGrid::Ptr bodiesRegion() const;

    Scene scene_;
    GridGeometry geometry_;
    SolidSet solids_;
    FluidSdfParams sdfParams_;
    Particles particles_;
    Emitters emitters_;
    std::optional<ParticleBins> bins_;
    openvdb::MaskGrid::Ptr band_;
    std::array<openvdb::FloatGrid::Ptr, 3> weights_;
    openvdb::FloatGrid::Ptr phi_, phiWetted_, kappa_, pressure_;
    openvdb::FloatGrid::Ptr kappaAcrossWalls_;  // κ⊥ at wetting walls, for the next ghosts
    MacVelocity u_, uOld_, mass_;
    std::unique_ptr<FluidCellIndex> cells_;
    double time_ = 0, lastDt_ = 0;
    int64_t step_ = 0;
    int bandLayers_ = 4;
};

}  // namespace capillary
