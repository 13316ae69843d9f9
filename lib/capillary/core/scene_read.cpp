// The typed read: the resolved tree (every value validated by the schema walk) into the
// Scene struct (scene_loader.h).
#include "capillary/core/scene_loader.h"

#include <charconv>
#include <filesystem>

namespace capillary::scene_loader {
namespace {

// ---- the typed scene (every value below was validated by resolveMap) ----

double number(const YAML::Node& n) {
    std::string s = n.Scalar();
    if (s[0] == '+') s.erase(0, 1);
    double v = 0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
}

int integer(const YAML::Node& n) { return int(std::stoll(n.Scalar())); }

Vec3d vec3(const YAML::Node& n) { return {number(n[0]), number(n[1]), number(n[2])}; }

Shape shape(const std::string& kind, const YAML::Node& n) {
    Shape s;
    if (kind == "box") s.kind = ShapeKind::Box, s.min = vec3(n["min"]), s.max = vec3(n["max"]);
    if (kind == "sphere")
        s.kind = ShapeKind::Sphere, s.center = vec3(n["center"]), s.radius = number(n["radius"]);
    if (kind == "half_space")
        s.kind = ShapeKind::HalfSpace, s.point = vec3(n["point"]), s.normal = vec3(n["normal"]);
    return s;
}

// A file named in a scene: a relative path is taken from the scene file's directory.
std::string relativeToScene(const std::string& path, const std::string& sceneFile) {
    namespace fs = std::filesystem;
    const fs::path file = path;
    const fs::path sceneDir = fs::path(sceneFile).parent_path();
    const bool fromFile = !sceneFile.empty() && sceneFile[0] != '<';
    return (file.is_relative() && fromFile ? sceneDir / file : file).lexically_normal().string();
}

// A mesh collider's source.
MeshSource meshSource(const YAML::Node& n, const std::string& sceneFile) {
    MeshSource m;
    m.file = relativeToScene(n["file"].Scalar(), sceneFile);
    m.scale = number(n["scale"]);
    m.offset = vec3(n["offset"]);
    if (n["sequence"].IsDefined()) {
        m.isSequence = true;
        m.sequence.first = integer(n["sequence"]["first"]);
        m.sequence.last = integer(n["sequence"]["last"]);
        m.sequence.fps = number(n["sequence"]["fps"]);
    }
    for (const YAML::Node& k : n["keyframes"]) {
        RigidKeyframe f;
        f.time = number(k["time"]);
        f.translation = vec3(k["translation"]);
        f.rotationAxis = vec3(k["rotation_axis"]);
        f.rotationDegrees = number(k["rotation_degrees"]);
        m.keyframes.push_back(f);
    }
    m.pivot = vec3(n["pivot"]);
    return m;
}

}  // namespace

Scene Loader::read(const YAML::Node& r) const {
    Scene s;
    s.sourceFile = source_;
    s.domain.min = vec3(r["domain"]["min"]);
    s.domain.max = vec3(r["domain"]["max"]);
    s.domain.dx = number(r["domain"]["dx"]);
    s.domain.walls =
        r["domain"]["walls"].Scalar() == "free_slip" ? WallSlip::Free : WallSlip::NoSlip;
    s.time.end = number(r["time"]["end"]);
    s.time.fps = number(r["time"]["fps"]);
    s.gravity = vec3(r["gravity"]);
    s.fluid.density = number(r["fluid"]["density"]);
    s.fluid.surfaceTension = number(r["fluid"]["surface_tension"]);
    s.fluid.viscosity = number(r["fluid"]["viscosity"]);
    s.fluid.curvature.smoothingIterations =
        integer(r["fluid"]["curvature"]["smoothing_iterations"]);
    s.fluid.curvature.limit = number(r["fluid"]["curvature"]["limit"]);
    s.fluid.curvature.fitRadius = integer(r["fluid"]["curvature"]["fit_radius"]);
    const YAML::Node ce = r["fluid"]["contact_extrapolation"];
    s.fluid.contactExtrapolation.depthVoxels = number(ce["depth"]);
    s.fluid.contactExtrapolation.smoothingIterations = integer(ce["smoothing_iterations"]);
    s.fluid.contactExtrapolation.smoothingBandVoxels = number(ce["smoothing_band"]);
    s.fluid.contactExtrapolation.ghostOffsetVoxels = number(ce["ghost_offset"]);
    for (const YAML::Node& e : r["fluid"]["bodies"]) {
        const auto kv = *e.begin();
        FluidBody b;
        b.shape = shape(kv.first.Scalar(), kv.second);
        b.velocity = vec3(kv.second["velocity"]);
        b.angularVelocity = vec3(kv.second["angular_velocity"]);
        s.fluid.bodies.push_back(b);
    }
    for (const YAML::Node& e : r["fluid"]["emitters"]) {
        const auto kv = *e.begin();
        FluidEmitter m;
        m.name = fmt::format("fluid.emitters[{}].{}", s.fluid.emitters.size(), kv.first.Scalar());
        m.shape = shape(kv.first.Scalar(), kv.second);
        m.velocity = vec3(kv.second["velocity"]);
        m.start = number(kv.second["start"]);
        m.end = number(kv.second["end"]);
        m.rate = number(kv.second["rate"]);
        s.fluid.emitters.push_back(m);
    }
    for (const YAML::Node& e : r["colliders"]) {
        const auto kv = *e.begin();
        Collider c;
        c.name = fmt::format("colliders[{}].{}", s.colliders.size(), kv.first.Scalar());
        c.shape = shape(kv.first.Scalar(), kv.second);
        if (kv.first.Scalar() == "mesh") c.isMesh = true, c.mesh = meshSource(kv.second, source_);
        c.roughness.viscosityMultiplier = number(kv.second["roughness"]["viscosity_multiplier"]);
        c.roughness.bandVoxels = number(kv.second["roughness"]["band_voxels"]);
        if (kv.second["contact_angle"].IsDefined())
            c.contactAngleDegrees = number(kv.second["contact_angle"]);
        for (const YAML::Node& g : kv.second["contact_angle_regions"]) {
            const auto rg = *g.begin();
            Collider::ContactAngleRegion region;
            region.name = fmt::format("{}.contact_angle_regions[{}].{}", c.name,
                                      c.contactAngleRegions.size(), rg.first.Scalar());
            region.shape = shape(rg.first.Scalar(), rg.second);
            region.degrees = number(rg.second["contact_angle"]);
            c.contactAngleRegions.push_back(region);
        }
        if (kv.second["contact_angle_vertices"].IsDefined())
            c.contactAngleVertices =
                relativeToScene(kv.second["contact_angle_vertices"].Scalar(), source_);
        s.colliders.push_back(c);
    }
    const YAML::Node v = r["solver"];
    s.solver.transfer = v["transfer"].Scalar() == "flip" ? Transfer::Flip : Transfer::Apic;
    s.solver.flipRatio = number(v["flip_ratio"]);
    s.solver.cfl = number(v["cfl"]);
    s.solver.capillaryCfl = number(v["capillary_cfl"]);
    s.solver.maxSubsteps = integer(v["max_substeps"]);
    s.solver.particlesPerCell = integer(v["particles_per_cell"]);
    s.solver.minParticlesPerCell = integer(v["min_particles_per_cell"]);
    s.solver.maxParticlesPerCell = integer(v["max_particles_per_cell"]);
    s.solver.particleRadius = number(v["particle_radius"]);
    s.solver.particleSearchRadius = number(v["particle_search_radius"]);
    s.solver.pressureRtol = number(v["pressure_rtol"]);
    s.solver.viscosityRtol = number(v["viscosity_rtol"]);
    s.solver.densityCorrection = number(v["density_correction"]);
    s.output.dir = r["output"]["dir"].Scalar();
    s.output.every = integer(r["output"]["every"]);
    s.output.diagnosticGrids = r["output"]["grids"].Scalar() == "diagnostic";
    return s;
}

}  // namespace capillary::scene_loader
