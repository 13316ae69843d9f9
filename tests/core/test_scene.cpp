// Scene loading: defaults, values, overrides, the resolved YAML, the default scene, help.
#include "scene_test_util.h"

#include "capillary/core/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace capillary {
namespace {

using test::contains;
using test::errorOf;
using test::kDomain;

const std::string kFull = R"(domain:
  min: [-0.5, 0, 0]
  max: [0.5, 1, 2]
  dx: 0.05
time: {end: 2.5, fps: 30}
gravity: [0, 0, -9.81]
fluid:
  density: 998.2
  bodies:
    - box: {min: [-0.5, 0, 0], max: [0, 0.5, 1], velocity: [1, 0, 0]}
    - sphere: {center: [0.2, 0.7, 1], radius: 0.1, angular_velocity: [0, 0, 3]}
colliders:
  - box: {min: [0.3, 0, 0], max: [0.4, 0.2, 2]}
  - sphere: {center: [0, 0.5, 1.5], radius: 0.2}
  - half_space: {point: [0, 0.1, 0], normal: [0, 3, 4]}
solver:
  transfer: flip
  flip_ratio: 0.9
  cfl: 2.5
  max_substeps: 50
  particles_per_cell: 12
  min_particles_per_cell: 4
  max_particles_per_cell: 20
  particle_radius: 1.2
  particle_search_radius: 2.4
  pressure_rtol: 1e-6
output: {dir: "results/run 1", every: 2}
)";

void expectSameScene(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.domain.min, b.domain.min);
    EXPECT_EQ(a.domain.max, b.domain.max);
    EXPECT_EQ(a.domain.dx, b.domain.dx);
    EXPECT_EQ(a.time.end, b.time.end);
    EXPECT_EQ(a.time.fps, b.time.fps);
    EXPECT_EQ(a.gravity, b.gravity);
    EXPECT_EQ(a.fluid.density, b.fluid.density);
    ASSERT_EQ(a.fluid.bodies.size(), b.fluid.bodies.size());
    for (size_t i = 0; i < a.fluid.bodies.size(); ++i) {
        const FluidBody &x = a.fluid.bodies[i], &y = b.fluid.bodies[i];
        EXPECT_EQ(x.shape.kind, y.shape.kind);
        EXPECT_EQ(x.shape.min, y.shape.min);
        EXPECT_EQ(x.shape.max, y.shape.max);
        EXPECT_EQ(x.shape.center, y.shape.center);
        EXPECT_EQ(x.shape.radius, y.shape.radius);
        EXPECT_EQ(x.velocity, y.velocity);
        EXPECT_EQ(x.angularVelocity, y.angularVelocity);
    }
    ASSERT_EQ(a.colliders.size(), b.colliders.size());
    for (size_t i = 0; i < a.colliders.size(); ++i) {
        const Collider &x = a.colliders[i], &y = b.colliders[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.shape.kind, y.shape.kind);
        EXPECT_EQ(x.shape.min, y.shape.min);
        EXPECT_EQ(x.shape.max, y.shape.max);
        EXPECT_EQ(x.shape.center, y.shape.center);
        EXPECT_EQ(x.shape.radius, y.shape.radius);
        EXPECT_EQ(x.shape.point, y.shape.point);
        EXPECT_EQ(x.shape.normal, y.shape.normal);
    }
    EXPECT_EQ(a.solver.transfer, b.solver.transfer);
    EXPECT_EQ(a.solver.flipRatio, b.solver.flipRatio);
    EXPECT_EQ(a.solver.cfl, b.solver.cfl);
    EXPECT_EQ(a.solver.maxSubsteps, b.solver.maxSubsteps);
    EXPECT_EQ(a.solver.particlesPerCell, b.solver.particlesPerCell);
    EXPECT_EQ(a.solver.minParticlesPerCell, b.solver.minParticlesPerCell);
    EXPECT_EQ(a.solver.maxParticlesPerCell, b.solver.maxParticlesPerCell);
    EXPECT_EQ(a.solver.particleRadius, b.solver.particleRadius);
    EXPECT_EQ(a.solver.particleSearchRadius, b.solver.particleSearchRadius);
    EXPECT_EQ(a.solver.pressureRtol, b.solver.pressureRtol);
    EXPECT_EQ(a.output.dir, b.output.dir);
    EXPECT_EQ(a.output.every, b.output.every);
}

TEST(Scene, FillsEveryDefault) {
    const Scene s = loadSceneFromString(
        kDomain + "fluid: {bodies: [{sphere: {center: [0.5, 0.5, 0.5], radius: 0.2}}]}\n",
        "minimal.yaml");
    EXPECT_EQ(s.sourceFile, "minimal.yaml");
    EXPECT_EQ(s.domain.min, (Vec3d{0, 0, 0}));
    EXPECT_EQ(s.domain.max, (Vec3d{1, 1, 1}));
    EXPECT_EQ(s.domain.dx, 0.1);
    EXPECT_EQ(s.time.end, 1.0);
    EXPECT_EQ(s.time.fps, 24);
    EXPECT_EQ(s.gravity, (Vec3d{0, -9.81, 0}));
    EXPECT_EQ(s.fluid.density, 1000);
    ASSERT_EQ(s.fluid.bodies.size(), 1u);
    EXPECT_EQ(s.fluid.bodies[0].shape.kind, ShapeKind::Sphere);
    EXPECT_EQ(s.fluid.bodies[0].velocity, (Vec3d{0, 0, 0}));
    EXPECT_EQ(s.fluid.bodies[0].angularVelocity, (Vec3d{0, 0, 0}));
    EXPECT_TRUE(s.colliders.empty());
    EXPECT_EQ(s.solver.transfer, Transfer::Apic);
    EXPECT_EQ(s.solver.flipRatio, 0.95);
    EXPECT_EQ(s.solver.cfl, 1.0);
    EXPECT_EQ(s.solver.maxSubsteps, 1000);
    EXPECT_EQ(s.solver.particlesPerCell, 8);
    EXPECT_EQ(s.solver.minParticlesPerCell, 0);
    EXPECT_EQ(s.solver.maxParticlesPerCell, 16);
    EXPECT_EQ(s.solver.particleRadius, 1.0);
    EXPECT_EQ(s.solver.particleSearchRadius, 2.0);
    EXPECT_EQ(s.solver.pressureRtol, 1e-8);
    EXPECT_EQ(s.output.dir, "out");
    EXPECT_EQ(s.output.every, 1);
    EXPECT_FALSE(s.output.diagnosticGrids);
    // The resolved YAML names every key, the defaulted ones too.
    for (const char* key :
         {"time:", "end: 1.0", "fps: 24", "gravity: [0, -9.81, 0]", "density: 1000",
          "velocity: [0, 0, 0]", "colliders: []", "transfer: apic", "flip_ratio: 0.95",
          "pressure_rtol: 1e-8", "dir: \"out\"", "every: 1"})
        EXPECT_TRUE(contains(s.resolvedYaml, key)) << s.resolvedYaml;
}

TEST(Scene, ReadsEveryValue) {
    const Scene s = loadSceneFromString(kFull, "full.yaml");
    EXPECT_EQ(s.domain.min, (Vec3d{-0.5, 0, 0}));
    EXPECT_EQ(s.domain.dx, 0.05);
    EXPECT_EQ(s.time.end, 2.5);
    EXPECT_EQ(s.time.fps, 30);
    EXPECT_EQ(s.gravity, (Vec3d{0, 0, -9.81}));
    EXPECT_EQ(s.fluid.density, 998.2);
    ASSERT_EQ(s.fluid.bodies.size(), 2u);
    EXPECT_EQ(s.fluid.bodies[0].shape.kind, ShapeKind::Box);
    EXPECT_EQ(s.fluid.bodies[0].shape.max, (Vec3d{0, 0.5, 1}));
    EXPECT_EQ(s.fluid.bodies[0].velocity, (Vec3d{1, 0, 0}));
    EXPECT_EQ(s.fluid.bodies[1].shape.kind, ShapeKind::Sphere);
    EXPECT_EQ(s.fluid.bodies[1].shape.radius, 0.1);
    EXPECT_EQ(s.fluid.bodies[1].angularVelocity, (Vec3d{0, 0, 3}));
    ASSERT_EQ(s.colliders.size(), 3u);
    EXPECT_EQ(s.colliders[0].name, "colliders[0].box");
    EXPECT_EQ(s.colliders[1].name, "colliders[1].sphere");
    EXPECT_EQ(s.colliders[1].shape.center, (Vec3d{0, 0.5, 1.5}));
    EXPECT_EQ(s.colliders[2].name, "colliders[2].half_space");
    EXPECT_EQ(s.colliders[2].shape.kind, ShapeKind::HalfSpace);
    EXPECT_NEAR(s.colliders[2].shape.normal[1], 0.6, 1e-15);  // [0, 3, 4] normalised
    EXPECT_NEAR(s.colliders[2].shape.normal[2], 0.8, 1e-15);
    EXPECT_EQ(s.solver.transfer, Transfer::Flip);
    EXPECT_EQ(s.solver.flipRatio, 0.9);
    EXPECT_EQ(s.solver.cfl, 2.5);
    EXPECT_EQ(s.solver.maxSubsteps, 50);
    EXPECT_EQ(s.solver.particlesPerCell, 12);
    EXPECT_EQ(s.solver.minParticlesPerCell, 4);
    EXPECT_EQ(s.solver.maxParticlesPerCell, 20);
    EXPECT_EQ(s.solver.particleRadius, 1.2);
    EXPECT_EQ(s.solver.pressureRtol, 1e-6);
    EXPECT_EQ(s.output.dir, "results/run 1");
    EXPECT_EQ(s.output.every, 2);
}

TEST(Scene, ResolvedYamlRoundTrips) {
    const Scene a = loadSceneFromString(kFull, "full.yaml", {"solver.cfl=0.5"});
    const Scene b = loadSceneFromString(a.resolvedYaml, "resolved.yaml");
    expectSameScene(a, b);
    EXPECT_EQ(b.solver.cfl, 0.5);
    EXPECT_EQ(a.resolvedYaml, b.resolvedYaml);
    // Strings stay strings for any YAML reader.
    const Scene d = loadSceneFromString(kDomain + "output: {dir: yes}\n", "t.yaml");
    EXPECT_TRUE(contains(d.resolvedYaml, "dir: \"yes\""));
    EXPECT_EQ(loadSceneFromString(d.resolvedYaml, "r.yaml").output.dir, "yes");
    // The minimal scene too: every default written out reads back the same.
    const Scene c = loadSceneFromString(defaultSceneYaml(), "<built-in>");
    expectSameScene(c, loadSceneFromString(c.resolvedYaml, "resolved.yaml"));
}

TEST(Scene, OverridesApplyBeforeValidation) {
    const Scene s = loadSceneFromString(
        kFull, "full.yaml",
        {" solver.cfl = 0.5", "gravity=[0,0,0]", "fluid.bodies.0.box.min=[-0.4, 0.1, 0]",
         "colliders.1.sphere.radius=0.05", "time={end: 3}", "gravity.1=-1",
         "output.dir=elsewhere"});
    EXPECT_EQ(s.solver.cfl, 0.5);
    EXPECT_EQ(s.gravity, (Vec3d{0, -1, 0}));
    EXPECT_EQ(s.fluid.bodies[0].shape.min, (Vec3d{-0.4, 0.1, 0}));
    EXPECT_EQ(s.colliders[1].shape.radius, 0.05);
    EXPECT_EQ(s.time.end, 3);
    EXPECT_EQ(s.time.fps, 24);  // the whole map was replaced, so fps is back to its default
    EXPECT_EQ(s.output.dir, "elsewhere");
    EXPECT_TRUE(contains(s.resolvedYaml, "cfl: 0.5"));
    // Keys and list elements that the file does not have are created.
    const Scene t =
        loadSceneFromString(kDomain, "test.yaml",
                            {"fluid.bodies.0.box.min=[0,0,0]", "fluid.bodies.0.box.max=[1,0.5,1]",
                             "colliders.0.half_space.point=[0,0,0]",
                             "colliders.0.half_space.normal=[0,2,0]", "solver.transfer=flip"});
    ASSERT_EQ(t.fluid.bodies.size(), 1u);
    EXPECT_EQ(t.fluid.bodies[0].shape.max, (Vec3d{1, 0.5, 1}));
    ASSERT_EQ(t.colliders.size(), 1u);
    EXPECT_EQ(t.colliders[0].shape.normal, (Vec3d{0, 1, 0}));
    EXPECT_EQ(t.solver.transfer, Transfer::Flip);
}

TEST(Scene, BadOverridesFailNamingTheOverride) {
    std::string m = errorOf(kFull, {"solver.cfll=0.5"});
    EXPECT_TRUE(contains(
        m, "--set solver.cfll=0.5: unknown key 'solver.cfll' (did you mean 'solver.cfl'?)"));
    EXPECT_TRUE(contains(m, "test.yaml"));
    m = errorOf(kFull, {"fluid.bodies.0.sphere.radus=1"});
    EXPECT_TRUE(contains(m,
                         "unknown key 'fluid.bodies[0].sphere.radus' (did you mean "
                         "'fluid.bodies[0].sphere.radius'?)"));
    m = errorOf(kFull, {"solver.cfl"});
    EXPECT_TRUE(contains(m, "--set solver.cfl: malformed override: expected key.path=value"));
    m = errorOf(kFull, {"solver..cfl=1"});
    EXPECT_TRUE(contains(m, "--set solver..cfl=1: malformed override"));
    m = errorOf(kFull, {"solver.cfl=20"});  // validated like a value in the file
    EXPECT_TRUE(contains(
        m, "--set solver.cfl=20: solver.cfl: expected a number in (0, 10] cells, found 20"));
    m = errorOf(kFull, {"gravity=[0, 1]"});
    EXPECT_TRUE(contains(m, "--set gravity=[0, 1]: gravity: expected a vec3"));
    m = errorOf(kFull, {"fluid.bodies.5.box.min=[0,0,0]"});
    EXPECT_TRUE(contains(m, "index 5 is past the end of 'fluid.bodies', which has 2 elements"));
    m = errorOf(kFull, {"solver.cfl=[1, 2"});
    EXPECT_TRUE(contains(m, "--set solver.cfl=[1, 2: the value is not valid YAML"));
    m = errorOf(kFull, {"colliders.0.half_space.point=[0,0,0]"});  // element 0 is a box
    EXPECT_TRUE(
        contains(m,
                 "colliders[0]: expected exactly one shape key (box | sphere | half_space | mesh), "
                 "found box, half_space"));
    m = errorOf(kDomain, {"colliders.0.box.min=[0,0,0]"});  // a new element, blamed on its override
    EXPECT_TRUE(contains(
        m, "--set colliders.0.box.min=[0,0,0]: colliders[0].box.max: missing required key"));
    m = errorOf(kFull, {"solver.cfl.x=1"});
    EXPECT_TRUE(
        contains(m, "unknown key 'solver.cfl.x': 'solver.cfl' is a number and has no keys"));
    m = errorOf(kFull, {"fluid.bodies.box.min=[0,0,0]"});
    EXPECT_TRUE(
        contains(m, "'fluid.bodies' is a list and has no keys (index its elements: 0, 1, ...)"));
}

TEST(Scene, DefaultSceneValidates) {
    const Scene s = loadSceneFromString(defaultSceneYaml(), "<built-in>");
    EXPECT_EQ(s.sourceFile, "<built-in>");
    EXPECT_EQ(s.domain.max, (Vec3d{0.16, 0.08, 0.08}));
    EXPECT_EQ(s.domain.dx, 0.0025);
    EXPECT_EQ(s.time.end, 0.5);
    EXPECT_EQ(s.time.fps, 24);
    ASSERT_EQ(s.fluid.bodies.size(), 1u);
    EXPECT_EQ(s.fluid.bodies[0].shape.max, (Vec3d{0.05, 0.05, 0.08}));
    ASSERT_EQ(s.colliders.size(), 1u);
    EXPECT_EQ(s.colliders[0].name, "colliders[0].sphere");
    EXPECT_EQ(s.colliders[0].shape.center, (Vec3d{0.11, 0.0, 0.04}));
    EXPECT_EQ(s.colliders[0].shape.radius, 0.02);
    EXPECT_EQ(s.output.dir, "out");
}

TEST(Scene, DiagnosticGridsAreChosenByOutputGrids) {
    EXPECT_TRUE(loadSceneFromString(kFull, "test.yaml", {"output.grids=diagnostic"})
                    .output.diagnosticGrids);
    EXPECT_FALSE(
        loadSceneFromString(kFull, "test.yaml", {"output.grids=standard"}).output.diagnosticGrids);
}

TEST(Scene, LoadsFromFile) {
    const auto dir = std::filesystem::temp_directory_path() / "capillary_test_scene";
    std::filesystem::create_directories(dir);
    const std::string good = (dir / "good.yaml").string(), bad = (dir / "bad.yaml").string();
    std::ofstream(good) << kFull;
    std::ofstream(bad) << kDomain << "solver:\n  cfl: 0\n";
    const Scene s = loadScene(good, {"output.every=3"});
    EXPECT_EQ(s.sourceFile, good);
    EXPECT_EQ(s.output.every, 3);
    std::string m;
    try {
        loadScene(bad);
    } catch (const Error& e) {
        m = e.what();
    }
    EXPECT_TRUE(contains(m, bad + ":3: solver.cfl: expected a number in (0, 10] cells, found 0"));
    std::filesystem::remove_all(dir);
}

TEST(Scene, SchemaHelpListsEveryKey) {
    const std::string help = sceneSchemaHelp();
    std::istringstream lines(help);
    std::string line, dx, cfl, transfer, radius;
    int count = 0;
    while (std::getline(lines, line)) {
        ++count;
        if (line.rfind("domain.dx ", 0) == 0) dx = line;
        if (line.rfind("solver.cfl ", 0) == 0) cfl = line;
        if (line.rfind("solver.transfer ", 0) == 0) transfer = line;
        if (line.rfind("fluid.bodies[].sphere.radius ", 0) == 0) radius = line;
    }
    EXPECT_GE(count, 40);
    for (const char* part : {"number", " m ", "required", "(0, inf)", "cell size"})
        EXPECT_TRUE(contains(dx, part));
    for (const char* part : {"number", "cells", "1.0", "(0, 10]", "voxels"})
        EXPECT_TRUE(contains(cfl, part));
    for (const char* part : {"enum", "apic", "apic|flip"}) EXPECT_TRUE(contains(transfer, part));
    EXPECT_TRUE(contains(radius, "required"));
}

}  // namespace
}  // namespace capillary
