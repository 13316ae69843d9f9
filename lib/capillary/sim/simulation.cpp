#include "capillary/sim/simulation.h"

#include "capillary/geometry/analytic_shape.h"
#include "capillary/geometry/solid_fractions.h"
#include "capillary/levelset/contact_angle.h"
#include "capillary/levelset/curvature.h"
#include "capillary/particles/advection.h"
#include "capillary/particles/particle_density.h"
#include "capillary/particles/seeding.h"
#include "capillary/particles/transfers.h"
#include "capillary/sim/velocity_extrapolation.h"
#include "capillary/solvers/pressure_projection.h"

#include <openvdb/tools/Morphology.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_reduce.h>

#include <cmath>

namespace capillary {

namespace {
double gravityMagnitude(const Scene& s) {
    return std::sqrt(s.gravity[0] * s.gravity[0] + s.gravity[1] * s.gravity[1] +
                     s.gravity[2] * s.gravity[2]);
}
}  // namespace

Simulation::Simulation(const Scene& scene) : Simulation(scene, std::nullopt) {}

Simulation::Simulation(const Scene& scene, std::optional<Particles> initial)
    : scene_(scene),
      geometry_(scene.domain.min, scene.domain.max, scene.domain.dx),
      solids_(scene.colliders, geometry_),
      emitters_(scene.fluid.emitters, geometry_, scene.solver.particlesPerCell) {
    // The band reaches ceil(cfl) + 3 voxels beyond the particles: they move at most cfl
    // voxels in a substep, the transfers reach one voxel, advection samples one more.
    bandLayers_ = int(std::ceil(scene.solver.cfl)) + 3;
    sdfParams_.radiusVoxels = scene.solver.particleRadius;
    sdfParams_.searchRadiusVoxels = scene.solver.particleSearchRadius;
    sdfParams_.ghostOffsetVoxels = scene.fluid.contactExtrapolation.ghostOffsetVoxels;
    // Mesh colliders exist on the grid only near fluid: build them around the bodies
    // before the bodies are seeded outside them, at t = 0 (the velocity over the first
    // thousandth of a frame).
    const double dt0 = 1.0 / scene.time.fps;
    if (solids_.hasMeshes()) solids_.moveTo(0.0, 1e-3 * dt0, *bodiesRegion());
    if (initial)
        particles_ = std::move(*initial);
    else
        seedBodies(
            geometry_, scene.fluid.bodies, solids_, scene.solver.particlesPerCell,
            seedingInset(sdfParams_.radiusVoxels, scene.solver.particlesPerCell, geometry_.dx()),
            particles_);

    // Initial divergence-free velocity for the first advection: the bodies' velocities
    // transferred to the grid and projected (without gravity). The projection's result
    // does not depend on dt (p scales as 1/dt), so the frame length stands in for it.
    // No curvature yet: surface tension's σκ does not scale with dt and would kick the
    // fluid by dt0·∇(σκ)/ρ; it enters with the first substep.
    updateColliders(1e-3 * dt0);
    bins_.emplace(ParticleBins::build(geometry_, particles_));
    buildFluidSdf();
    extrapolateContactAngle();
    particlesToGrid(/*dt=*/0.0);
    SubstepStats unused;
    solvePressure(dt0, unused);
    extrapolateVelocity();
}

TimeStep Simulation::nextTimeStep(double timeToFrame) const {
    StepLimits l;
    // Moving colliders count: a solid may not cross more than cfl voxels per substep
    // either, or it would pass through fluid it never saw.
    l.maxSpeed = std::max(maxParticleSpeed(), solids_.maxSpeed(time_, time_ + timeToFrame));
    l.gravity = gravityMagnitude(scene_);
    l.dx = geometry_.dx();
    l.cfl = scene_.solver.cfl;
    l.density = scene_.fluid.density;
    l.surfaceTension = scene_.fluid.surfaceTension;
    l.capillaryCfl = scene_.solver.capillaryCfl;
    l.frameLength = 1.0 / scene_.time.fps;
    l.maxSubsteps = scene_.solver.maxSubsteps;
    return chooseTimeStep(l, timeToFrame);
}

SubstepStats Simulation::substep(const TimeStep& ts) {
    SubstepStats stats;
    const double dt = ts.dt;
    StageTimes& t = stats.seconds;
    // The stages, one a line, in DESIGN's order.
    // clang-format off
    { ScopedStage s(t, Stage::ColliderUpdate);      updateColliders(dt); }
    { ScopedStage s(t, Stage::AdvectParticles);     advectParticles(dt); }
    { ScopedStage s(t, Stage::FluidSdf);            buildFluidSdf(); }
    { ScopedStage s(t, Stage::ContactAngle);        extrapolateContactAngle(); }
    { ScopedStage s(t, Stage::Curvature);           computeCurvature(); }
    { ScopedStage s(t, Stage::ParticlesToGrid);     particlesToGrid(dt); }
    { ScopedStage s(t, Stage::Viscosity);           solveViscosity(dt, stats); }
    { ScopedStage s(t, Stage::Pressure);            solvePressure(dt, stats); }
    { ScopedStage s(t, Stage::ExtrapolateVelocity); extrapolateVelocity(); }
    { ScopedStage s(t, Stage::GridToParticles);     gridToParticles(dt, stats); }
    // clang-format on

    time_ += dt;
    lastDt_ = dt;
    ++step_;
    stats.step = step_;
    stats.time = time_;
    stats.dt = dt;
    stats.limit = ts.limit;
    stats.particles = particles_.size();
    stats.fluidCells = cells_ ? cells_->size() : 0;
    const Volumes v = volumes();  // one pass over the band for both
    stats.volume = v.levelSet;
    stats.liquidVolume = v.liquid;
    stats.bandVoxels = band_ ? int64_t(band_->activeVoxelCount()) : 0;
    stats.kineticEnergy = kineticEnergy();
    stats.maxSpeed = maxParticleSpeed();
    return stats;
}

// 1. The region the substep works on (the band around the particles), the mesh
// colliders moved to t + dt within it (φs and the forward-differenced solid velocity),
// and the solid face fractions on it.
void Simulation::updateColliders(double dt) {
    buildBand();
    if (solids_.hasMeshes()) solids_.moveTo(time_, time_ + dt, *band_);
    weights_ = computeFaceWeights(geometry_, solids_, *band_);
}

// 2. Advect in last substep's divergence-free, extrapolated velocity; then sort.
void Simulation::advectParticles(double dt) {
    capillary::advectParticles(geometry_, u_, wallGhost(), solids_, dt, particles_);
    bins_.emplace(ParticleBins::build(geometry_, particles_));
}

// 3. Fluid SDF from the particles.
void Simulation::buildFluidSdf() {
    const bool wets = solids_.hasContactAngles();
    phi_ = capillary::buildFluidSdf(geometry_, particles_, sdfParams_, wets ? &solids_ : nullptr,
                                    wets ? phi_.get() : nullptr,
                                    wets ? kappaAcrossWalls_.get() : nullptr);
}

// 4. φf continued into the solids at their contact angles (skipped when none has one).
void Simulation::extrapolateContactAngle() {
    if (!solids_.hasContactAngles()) {
        phiWetted_ = phi_;
        return;
    }
    ContactAngleParams p;
    p.depthVoxels = scene_.fluid.contactExtrapolation.depthVoxels;
    p.smoothingIterations = scene_.fluid.contactExtrapolation.smoothingIterations;
    p.smoothingBandVoxels = scene_.fluid.contactExtrapolation.smoothingBandVoxels;
    phiWetted_ = capillary::extrapolateContactAngle(geometry_, *phi_, solids_, *band_, p);
}

// 5. Curvature of the wetted φf for the surface-tension boundary value (skipped without σ).
void Simulation::computeCurvature() {
    if (scene_.fluid.surfaceTension <= 0) return;
    CurvatureParams p;
    p.smoothingIterations = scene_.fluid.curvature.smoothingIterations;
    p.limit = scene_.fluid.curvature.limit;
    p.fitRadius = scene_.fluid.curvature.fitRadius;
    p.wallReachVoxels = sdfParams_.searchRadiusVoxels;
    // κ⊥ for the ghosts' shear (fluid_sdf.h), where colliders wet and the shear corrects.
    const bool across = solids_.hasContactAngles() && sdfParams_.ghostOffsetVoxels > 0;
    kappa_ = capillary::computeCurvature(geometry_, *phiWetted_, p, across ? &solids_ : nullptr,
                                         across ? &kappaAcrossWalls_ : nullptr);
}

// 6. Particle→grid transfer (faces no particle reaches filled from their neighbours),
// then gravity on every face.
void Simulation::particlesToGrid(double dt) {
    u_ = MacVelocity::create(geometry_, *band_);
    capillary::particlesToGrid(geometry_, particles_, *bins_, wallGhost(), scene_.solver.transfer,
                               u_, mass_);
    fillEmptyFaces(geometry_, mass_, bandLayers_ + 1, u_);
    uOld_ = u_.deepCopy();
    for (int a = 0; a < 3; ++a) {
        const float dv = float(scene_.gravity[size_t(a)] * dt);
        if (dv == 0.f) continue;
        openvdb::tree::LeafManager<openvdb::FloatTree> leaves(u_.comp[a]->tree());
        leaves.foreach ([dv](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
            for (auto it = leaf.beginValueOn(); it; ++it) it.setValue(it.getValue() + dv);
        });
    }
}

// 7. Implicit variational viscosity (skipped without μ); before the pressure, which
// makes its result divergence-free again (solvers/viscosity_solve.h says why).
void Simulation::solveViscosity(double dt, SubstepStats& stats) {
    if (scene_.fluid.viscosity <= 0) return;
    const ViscosityResult r = capillary::solveViscosity(viscosityInputs(dt), u_);
    stats.viscosityIterations = r.solve.iterations;
}

ViscosityInputs Simulation::viscosityInputs(double dt) const {
    ViscosityInputs in;
    in.geometry = &geometry_;
    in.phi = phiWetted_.get();
    in.solids = &solids_;
    in.band = band_.get();
    in.density = scene_.fluid.density;
    in.viscosity = scene_.fluid.viscosity;
    in.dt = dt;
    in.walls = scene_.domain.walls;
    in.solve.rtol = scene_.solver.viscosityRtol;
    return in;
}

// 8. Variational pressure projection.
void Simulation::solvePressure(double dt, SubstepStats& stats) {
    cells_ = std::make_unique<FluidCellIndex>(
        FluidCellIndex::build(geometry_, *phiWetted_, weights_, *band_));
    PressureInputs in = pressureInputs(dt);
    const openvdb::FloatGrid::Ptr target = densityCorrectionDivergence(
        geometry_, *phi_, mass_, *band_, solids_, scene_.solver.particlesPerCell,
        scene_.solver.densityCorrection, dt);
    in.targetDivergence = target.get();
    const PressureResult r = projectPressure(in, u_);
    pressure_ = r.pressure;
    stats.pressureIterations = r.solve.iterations;
    stats.pressureResidual = r.solve.residual;
}

PressureInputs Simulation::pressureInputs(double dt) const {
    PressureInputs in;
    in.geometry = &geometry_;
    in.phi = phiWetted_.get();
    in.faceWeights = &weights_;
    in.solids = &solids_;
    in.cells = cells_.get();
    in.density = scene_.fluid.density;
    in.dt = dt;
    in.solve.rtol = scene_.solver.pressureRtol;
    in.surfaceTension = scene_.fluid.surfaceTension;
    in.curvature = kappa_.get();
    return in;
}

// 9. Velocity into the air band and the solids.
void Simulation::extrapolateVelocity() {
    const bool noSlip = scene_.fluid.viscosity > 0;
    capillary::extrapolateVelocity(geometry_, solids_, weights_, *cells_, bandLayers_ + 1, noSlip,
                                   u_);
}

// 10. Grid→particle transfer, then reseeding, then the emitters' liquid over
// [t, t + dt] (particles/emitters.h).
void Simulation::gridToParticles(double dt, SubstepStats& stats) {
    capillary::gridToParticles(geometry_, u_, uOld_, wallGhost(), scene_.solver.transfer,
                               scene_.solver.flipRatio, particles_);
    // Only where the surface is farther than a kernel radius (r + R voxels): nearer, the
    // averaged-sphere surface moves with every particle added, and filling its edge
    // cells grows the liquid without bound (a dam break would fill its box).
    // (capped half a voxel inside the SDF's narrow band, beyond which φf reads −band).
    const double reseedDepth =
        std::min(scene_.solver.particleRadius + scene_.solver.particleSearchRadius,
                 sdfParams_.halfWidth - 0.5) *
        geometry_.dx();
    const ReseedCounts rc = reseedParticles(
        geometry_, *bins_, *phi_, *band_, u_, wallGhost(), solids_, scene_.solver.transfer,
        scene_.solver.particlesPerCell, scene_.solver.minParticlesPerCell,
        scene_.solver.maxParticlesPerCell, reseedDepth, uint64_t(step_), particles_);
    stats.reseedAdded = rc.added;
    stats.reseedRelocated = rc.relocated;
    if (!emitters_.empty())
        stats.emitted =
            emitters_.emit(time_, time_ + dt, solids_, uint64_t(step_), particles_).added;
}

WallGhost Simulation::wallGhost() const {
    return scene_.fluid.viscosity > 0 && scene_.domain.walls == WallSlip::NoSlip
               ? WallGhost::NoSlip
               : WallGhost::FreeSlip;
}

void Simulation::buildBand() {
    band_ = openvdb::MaskGrid::create(false);
    band_->setTransform(geometry_.transform());
    auto acc = band_->getAccessor();
    for (const openvdb::Vec3f& x : particles_.position)
        acc.setValueOn(geometry_.cellOf(openvdb::Vec3d(x)));
    // Emitters that have not ended: mesh colliders must be on the grid where their
    // particles are placed (analytic colliders are exact everywhere).
    if (solids_.hasMeshes())
        for (size_t i = 0; i < emitters_.size(); ++i) {
            openvdb::Coord a, c;
            if (!emitters_.activeAfter(i, time_) || !emitters_.cellBounds(i, &a, &c)) continue;
            for (auto ijk = openvdb::CoordBBox(a, c).begin(); ijk; ++ijk) acc.setValueOn(*ijk);
        }
    openvdb::tools::dilateActiveValues(band_->tree(), bandLayers_,
                                       openvdb::tools::NN_FACE_EDGE_VERTEX,
                                       openvdb::tools::IGNORE_TILES);
    // Domain cells plus the layer of upper wall faces (voxel index = cell count).
    const openvdb::Coord& n = geometry_.cells();
    band_->tree().clip(openvdb::CoordBBox(openvdb::Coord(0), n));
    // Every loop of the substep walks leaf voxels: no active tiles may hide cells.
    band_->tree().voxelizeActiveTiles();
}

// The cells of the fluid bodies' and emitters' bounding boxes (clipped to the domain),
// dilated like the band: where the first substeps will work.
openvdb::MaskGrid::Ptr Simulation::bodiesRegion() const {
    auto region = openvdb::MaskGrid::create(false);
    region->setTransform(geometry_.transform());
    const openvdb::Coord n = geometry_.cells();
    for (const FluidBody& b : scene_.fluid.bodies) {
        const Shape& s = b.shape;
        openvdb::Vec3d lo = toVec(s.min), hi = toVec(s.max);
        if (s.kind == ShapeKind::Sphere)
            lo = toVec(s.center) - openvdb::Vec3d(s.radius),
            hi = toVec(s.center) + openvdb::Vec3d(s.radius);
        openvdb::Coord a = geometry_.cellOf(lo), c = geometry_.cellOf(hi);
        a = openvdb::Coord::maxComponent(a, openvdb::Coord(0));
        c = openvdb::Coord::minComponent(c, n.offsetBy(-1));
        if (a[0] > c[0] || a[1] > c[1] || a[2] > c[2]) continue;
        region->tree().denseFill(openvdb::CoordBBox(a, c), true, true);
    }
    for (size_t i = 0; i < emitters_.size(); ++i) {
        openvdb::Coord a, c;
        if (emitters_.cellBounds(i, &a, &c))
            region->tree().denseFill(openvdb::CoordBBox(a, c), true, true);
    }
    openvdb::tools::dilateActiveValues(region->tree(), bandLayers_,
                                       openvdb::tools::NN_FACE_EDGE_VERTEX,
                                       openvdb::tools::EXPAND_TILES);
    return region;
}

double Simulation::fluidVolume() const { return volumes().levelSet; }

double Simulation::liquidVolume() const { return volumes().liquid; }

Simulation::Volumes Simulation::volumes() const {
    if (!phi_ || !band_) return {};
    const double dx = geometry_.dx();
    const double inset =
        seedingInset(scene_.solver.particleRadius, scene_.solver.particlesPerCell, dx);
    double cells = 0, liquidCells = 0;
    auto acc = phi_->getConstAccessor();
    const bool mirrored = solids_.hasContactAngles();  // φf continues into those solids
    for (auto it = band_->cbeginValueOn(); it; ++it) {
        if (!geometry_.insideDomain(it.getCoord())) continue;
        if (mirrored && solids_.phi(geometry_.cellCenter(it.getCoord())) <= 0) continue;
        const double phi = acc.getValue(it.getCoord());
        cells += std::clamp(0.5 - phi / dx, 0.0, 1.0);
        liquidCells += std::clamp(0.5 - (phi + inset) / dx, 0.0, 1.0);
    }
    return {cells * dx * dx * dx, liquidCells * dx * dx * dx};
}

double Simulation::maxParticleSpeed() const {
    double m = 0;
    for (const auto& v : particles_.velocity) m = std::max(m, double(v.length()));
    return m;
}

double Simulation::kineticEnergy() const {
    const double dx = geometry_.dx();
    const double mass = scene_.fluid.density * dx * dx * dx / scene_.solver.particlesPerCell;
    double e = 0;
    for (const auto& v : particles_.velocity) e += 0.5 * mass * v.lengthSqr();
    return e;
}

}  // namespace capillary
