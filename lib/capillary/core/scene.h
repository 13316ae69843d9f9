// capillary/core/scene.h — the scene description: what a YAML scene file says, in SI units.
//
//   capillary::Scene scene = capillary::loadScene("cases/dam-break/scene.yaml",
//                                                 /*overrides=*/{"solver.cfl=0.5"});
//
// A scene is validated strictly against one declared schema (scene_schema.cpp): every
// key has a type, a unit, a default, a range and a line of help; an unknown key, a wrong
// type or a value out of range throws capillary::Error naming the file, the key path
// and the line. `capillary-run --help-scene` prints the schema.
//
// YAML layout (every key optional unless marked required):
//
//   domain:   {min: [x,y,z] m (required), max: [x,y,z] m (required), dx: m (required),
//              walls: no_slip | free_slip = no_slip (viscous condition; free_slip walls
//              are symmetry planes)}
//   time:     {end: s = 1.0, fps: 1/s = 24}
//   gravity:  [gx,gy,gz] m/s^2 = [0,-9.81,0]
//   fluid:
//     density: kg/m^3 = 1000
//     surface_tension: N/m = 0         (σ; water 0.072; 0 switches surface tension off)
//     viscosity: Pa s = 0              (μ; water 1.0e-3; 0 switches the viscosity stage off)
//     curvature: {smoothing_iterations: = 0 (mean-filter passes over φf before κ),
//                 limit: 1/dx = 2      (|κ| ≤ limit/dx, see levelset/curvature.h),
//                 fit_radius: cells = 2 (κ of a paraboloid fitted to the surface within it;
//                 0 = central differences of φf)}
//     contact_extrapolation: {depth: cells = 4, smoothing_iterations: = 0,
//                 smoothing_band: cells = 2,   (stage 4, levelset/contact_angle.h)
//                 ghost_offset: cells = 0.5}   (the ghosts' shear on curved surfaces,
//                                               levelset/fluid_sdf.h; 0 = shear at θ)
//     bodies:                       # a list; each element has exactly one shape key
//       - box:    {min: [..] m, max: [..] m, velocity: [..] m/s = [0,0,0],
//                  angular_velocity: [..] rad/s = [0,0,0]}
//       - sphere: {center: [..] m, radius: m, velocity: [..] m/s = [0,0,0],
//                  angular_velocity: [..] rad/s = [0,0,0]}
//     emitters:                     # a list; each element has exactly one shape key
//       - box:    {min: [..] m, max: [..] m, velocity: [..] m/s = [0,0,0],
//                  start: s = 0, end: s = 1e9 (effectively never), rate: m^3/s (required)}
//       - sphere: {center: [..] m, radius: m, velocity, start, end, rate (as for box)}
//       (between start and end, rate m^3/s of liquid appears as particles inside the
//       shape, outside colliders, moving at velocity; particles/emitters.h)
//   colliders:                      # a list; each element has exactly one shape key
//     - box:        {min: [..] m, max: [..] m}
//     - sphere:     {center: [..] m, radius: m}
//     - half_space: {point: [..] m, normal: [..] (normalised on load)}
//     - mesh:       {file: path (required; relative to the scene file), scale: = 1,
//                    offset: [..] m = [0,0,0],
//                    sequence: {first: (required), last: (required), fps: = 24}
//                              (file is then a pattern: head.%04d.obj),
//                    keyframes: [{time: s (required), translation: [..] m = [0,0,0],
//                                 rotation_axis: [..] = [0,0,1], rotation_degrees: = 0}],
//                    pivot: [..] m = [0,0,0]}   (sequence or keyframes, not both)
//       each shape may add roughness: {viscosity_multiplier: = 1, band_voxels: cells = 1}
//       (μ × multiplier within the band of the surface: the talk's 10× in one voxel)
//       and contact_angle: deg in [0, 180] (absent: no extrapolation into this solid),
//       varied over the surface by contact_angle_regions: [{box: {min, max, contact_angle}}
//       | {sphere: {center, radius, contact_angle}}] (the first region holding a surface
//       point wins; a mesh's regions hold its rest points, so they move with the skin)
//       and, for meshes, contact_angle_vertices: path (one angle in deg per file vertex,
//       overriding both); see geometry/wetting.h
//   solver:
//     transfer: apic | flip = apic
//     flip_ratio: [0,1] = 0.95        (FLIP/PIC blend; only with transfer: flip)
//     cfl: (0, 10] = 1.0              (voxels a particle may move per substep)
//     capillary_cfl: (0, 10] = 1.0    (c in dt ≤ c √(ρ dx³/(2πσ)), with surface tension;
//                                      sim/time_step.h has the measurements)
//     max_substeps: per frame = 1000
//     particles_per_cell: = 8         (seeding density)
//     min_particles_per_cell / max_particles_per_cell: = 0 / 16 (reseeding range; adding
//                                      is off by default: the density correction keeps
//                                      the spacing, and adding near the surface grows it)
//     particle_radius: voxels = 1.0   (r of the Zhu-Bridson fluid surface; 1.0 keeps every
//                                      particle inside φf < 0, where 0.6 fits the seeded
//                                      shape better but lets particles cross the surface
//                                      and jitter)
//     particle_search_radius: voxels = 2.0   (R >= particle_radius)
//     pressure_rtol: = 1e-8           (default KSP rtol; -pressure_ksp_rtol overrides)
//     viscosity_rtol: = 1e-6          (default KSP rtol; -viscosity_ksp_rtol overrides)
//     density_correction: [0,1] = 0.1 (particle-density drift removed per substep)
//   output: {dir: path = "out", every: frames = 1}
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace capillary {

using Vec3d = std::array<double, 3>;

enum class ShapeKind { Box, Sphere, HalfSpace };

// An analytic shape. Box uses min/max; Sphere uses center/radius; HalfSpace uses
// point/normal (solid on the side the normal points away from: φ = (x−point)·normal).
struct Shape {
    ShapeKind kind = ShapeKind::Box;
    Vec3d min{0, 0, 0}, max{0, 0, 0};
    Vec3d center{0, 0, 0};
    double radius = 0;
    Vec3d point{0, 0, 0}, normal{0, 1, 0};
};

struct FluidBody {
    Shape shape;                     // Box or Sphere
    Vec3d velocity{0, 0, 0};         // m/s, initial
    Vec3d angularVelocity{0, 0, 0};  // rad/s about the body's centre, initial
};

// A source of liquid (particles/emitters.h): between `start` and `end` it adds `rate`
// m³/s of liquid as particles inside its shape, moving at `velocity`.
struct FluidEmitter {
    std::string name;         // "fluid.emitters[i].<shape>" for messages
    Shape shape;              // Box or Sphere
    Vec3d velocity{0, 0, 0};  // m/s of the emitted particles
    double start = 0;         // s
    double end = 1e9;         // s (the default: effectively never)
    double rate = 0;          // m³/s, > 0
};

// A rigid pose of a mesh collider at a time: rotation about the collider's pivot, then
// translation. Between keyframes the translation is linear in time and the rotation a
// slerp; before the first and after the last the nearest keyframe holds.
struct RigidKeyframe {
    double time = 0;              // s
    Vec3d translation{0, 0, 0};   // m
    Vec3d rotationAxis{0, 0, 1};  // normalised on load
    double rotationDegrees = 0;
};

// Where a mesh collider's surface comes from and how it moves. World position of a file
// vertex p at rest: scale·p + offset.
struct MeshSource {
    std::string file;  // a mesh, or with a sequence a pattern holding one
                       // printf integer field (head.%04d.obj)
    double scale = 1;
    Vec3d offset{0, 0, 0};  // m
    // A numbered sequence: frame k (first ≤ k ≤ last) is shown at time (k − first)/fps;
    // vertices move linearly between frames, and hold the last frame after it.
    bool isSequence = false;
    struct Sequence {
        int first = 0;
        int last = 0;
        double fps = 24;
    } sequence;
    // Rigid motion of a single mesh (empty: static).
    std::vector<RigidKeyframe> keyframes;
    Vec3d pivot{0, 0, 0};  // m, world: the rotation centre
};

struct Collider {
    std::string name;  // "colliders[i].<shape>" for messages
    Shape shape;       // analytic colliders; mesh colliders use `mesh`
    bool isMesh = false;
    MeshSource mesh;
    // μ × viscosityMultiplier within bandVoxels·dx of the surface (and inside it).
    struct Roughness {
        double viscosityMultiplier = 1;
        double bandVoxels = 1;
    } roughness;
    // Static contact angle through the liquid, 0–180°; absent: φf is not extrapolated into
    // this collider (the talk's hydrophobic 180° look). With regions or a vertex file it is
    // the value of the surface neither covers (geometry/wetting.h).
    std::optional<double> contactAngleDegrees;
    struct ContactAngleRegion {
        std::string name;  // "colliders[i].<shape>.contact_angle_regions[j].<shape>"
        Shape shape;       // Box or Sphere; meshes: in rest coordinates
        double degrees = 90;
    };
    std::vector<ContactAngleRegion> contactAngleRegions;  // the first holding a point wins
    std::string contactAngleVertices;  // mesh only: one angle (deg) per file vertex; "" none
};

enum class Transfer { Apic, Flip };

// The viscous condition on the domain walls (no fluid crosses them either way).
enum class WallSlip { NoSlip, Free };

struct Scene {
    std::string sourceFile;    // the YAML file it came from ("<built-in>" for the default)
    std::string resolvedYaml;  // the full scene with every default filled in

    struct Domain {
        Vec3d min{}, max{};
        double dx = 0;
        WallSlip walls = WallSlip::NoSlip;
    } domain;
    struct Time {
        double end = 1.0;
        double fps = 24;
    } time;
    Vec3d gravity{0, -9.81, 0};
    struct Fluid {
        double density = 1000;
        double surfaceTension = 0;  // N/m; 0 = off
        double viscosity = 0;       // Pa·s; 0 = off
        struct Curvature {
            int smoothingIterations = 0;  // mean-filter passes over φf before κ
            double limit = 2.0;           // |κ| ≤ limit / dx
            int fitRadius = 2;            // voxels, paraboloid fit of the surface; 0 = differences
        } curvature;
        // DESIGN stage 4 (levelset/contact_angle.h), for colliders with a contact angle.
        struct ContactExtrapolation {
            double depthVoxels = 4;          // Algorithm 1 where φs ≤ 0 and φf < depth·dx
            int smoothingIterations = 0;     // Gaussian passes near the solid surface
            double smoothingBandVoxels = 2;  // ... within this distance of it
            double ghostOffsetVoxels = 0.5;  // δ of the ghosts' shear (levelset/fluid_sdf.h)
        } contactExtrapolation;
        std::vector<FluidBody> bodies;
        std::vector<FluidEmitter> emitters;
    } fluid;
    std::vector<Collider> colliders;
    struct Solver {
        Transfer transfer = Transfer::Apic;
        double flipRatio = 0.95;
        double cfl = 1.0;
        double capillaryCfl = 1.0;  // c in dt ≤ c √(ρ dx³ / (2πσ))
        int maxSubsteps = 1000;
        int particlesPerCell = 8;
        int minParticlesPerCell = 0;
        int maxParticlesPerCell = 16;
        double particleRadius = 1.0;        // voxels (r / dx)
        double particleSearchRadius = 2.0;  // voxels (R / dx)
        double pressureRtol = 1e-8;
        double viscosityRtol = 1e-6;
        double densityCorrection = 0.1;  // per substep, see particles/particle_density.h
    } solver;
    struct Output {
        std::string dir = "out";
        int every = 1;
        bool diagnosticGrids = false;  // output.grids: diagnostic (io/frame_writer.h)
    } output;
};

// Loads and validates a scene file, applying `overrides` ("key.path=value", the value
// parsed as YAML; list elements addressed by index, e.g. "fluid.bodies.0.box.min=[0,0,0]")
// before validation. Throws capillary::Error on any problem.
Scene loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

// Same, from YAML text (`sourceName` is used in messages).
Scene loadSceneFromString(const std::string& yaml, const std::string& sourceName,
                          const std::vector<std::string>& overrides = {});

// The built-in default scene (a dam break around a sphere collider) as YAML text.
const std::string& defaultSceneYaml();

// Every declared key with type, unit, default, range and help, one per line.
std::string sceneSchemaHelp();

// The same as a Markdown reference (docs/scene-reference.md): an introduction, then one
// section per top-level key with a table of key, type, unit, default, range and meaning.
std::string sceneSchemaMarkdown();

}  // namespace capillary
