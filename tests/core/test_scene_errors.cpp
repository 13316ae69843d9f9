// Scene validation: every class of bad input fails with the file, the line, the key path
// and what was expected vs found.
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace capillary {
namespace {

using test::contains;
using test::errorOf;
using test::kDomain;

// A scene and the message parts its error must have.
struct Case {
    std::string yaml, where, what;
};

void expectAll(const std::vector<Case>& cases) {
    for (const Case& c : cases) {
        SCOPED_TRACE(c.yaml);
        EXPECT_SCENE_ERROR(c.yaml, c.where, c.what);
    }
}

const std::string kBodies = "fluid:\n  bodies:\n";  // lines 2-3 after kDomain

TEST(SceneErrors, UnknownKeys) {
    expectAll({
        {kDomain + "solver:\n  cfll: 0.5\n",
         "test.yaml:3:", "unknown key 'solver.cfll' (did you mean 'solver.cfl'?)"},
        {kDomain + "gravty: [0, 0, 0]\n",
         "test.yaml:2:", "unknown key 'gravty' (did you mean 'gravity'?)"},
        {kDomain + "cfl: 1\n", "test.yaml:2:", "unknown key 'cfl' ('cfl' is a key of 'solver')"},
        {kDomain + "viscosity: 1\n",
         "test.yaml:2:", "unknown key 'viscosity' ('viscosity' is a key of 'fluid')"},
        {kDomain + "colour: red\n", "test.yaml:2:",
         "unknown key 'colour'; expected one of: domain, time, gravity, fluid, colliders, "
         "solver, output"},
        {kDomain +
             "colliders:\n  - box: {min: [0, 0, 0], max: [1, 1, 1], roughness: {multiplier: 10}}\n",
         "test.yaml:3:", "unknown key 'colliders[0].box.roughness.multiplier'"},
        {"domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 0.1, walls: sticky}\n",
         "test.yaml:1:", "domain.walls"},
        {kDomain + "output: {grids: everything}\n", "test.yaml:2:", "output.grids"},
        {kDomain + kBodies + "    - sphere: {center: [0.5, 0.5, 0.5], radius: 0.1, colour: red}\n",
         "test.yaml:4:", "unknown key 'fluid.bodies[0].sphere.colour'"},
        {kDomain + kBodies +
             "    - box: {min: [0, 0, 0], max: [1, 1, 1]}\n    - spher: {radius: 1}\n",
         "test.yaml:5:",
         "unknown key 'fluid.bodies[1].spher' (did you mean 'fluid.bodies[1].sphere'?)"},
        {kDomain + kBodies + "    - half_space: {point: [0, 0, 0], normal: [0, 1, 0]}\n",
         "test.yaml:4:", "unknown key 'fluid.bodies[0].half_space'"},
        {kDomain + "time:\n  end: 1\n  end: 2\n", "test.yaml:4:", "duplicate key 'time.end'"},
    });
}

TEST(SceneErrors, WrongTypes) {
    expectAll({
        {"domain: {min: [0, 0, 0], max: [1, 1, 1], dx: abc}\n", "test.yaml:1: domain.dx",
         "expected a number, found 'abc'"},
        {"domain: {min: [0, 0, 0], max: [1, 1, 1], dx: \"0.1\"}\n", "test.yaml:1: domain.dx",
         "expected a number, found quoted string '0.1'"},
        {"domain:\n  min: [0, 0]\n  max: [1, 1, 1]\n  dx: 0.1\n", "test.yaml:2: domain.min",
         "expected a vec3 [x, y, z] of 3 numbers, found a sequence of 2 entries"},
        {kDomain + "gravity: 9.81\n", "test.yaml:2: gravity",
         "expected a vec3 [x, y, z] of 3 numbers, found '9.81'"},
        {kDomain + "gravity:\n  - 0\n  - g\n  - 0\n", "test.yaml:4: gravity[1]",
         "expected a number, found 'g'"},
        {kDomain + "solver:\n  particles_per_cell: 8.5\n", "test.yaml:3: solver.particles_per_cell",
         "expected an integer, found '8.5'"},
        {kDomain + "solver: {transfer: flpi}\n", "test.yaml:2: solver.transfer",
         "expected one of apic | flip, found 'flpi' (did you mean 'flip'?)"},
        {kDomain + "time: 3\n", "test.yaml:2: time", "expected a map, found '3'"},
        {kDomain + kBodies + "    box: {min: [0, 0, 0], max: [1, 1, 1]}\n",
         "test.yaml:4: fluid.bodies", "expected a list (a YAML sequence), found a map of 1 keys"},
        {kDomain + "output: {dir: [a]}\n", "test.yaml:2: output.dir",
         "expected a string, found a sequence of 1 entries"},
        {kDomain + "time:\n  end:\n", "test.yaml:3: time.end", "expected a number, found null"},
        {"- a\n- b\n", "test.yaml:1",
         "expected a map of scene keys at the top level, found a sequence of 2 entries"},
    });
}

TEST(SceneErrors, NonFiniteNumbers) {
    expectAll({
        {"domain: {min: [0, 0, 0], max: [1, 1, 1], dx: .nan}\n", "test.yaml:1: domain.dx",
         "expected a finite number, found '.nan'"},
        {kDomain + "time: {end: .inf}\n", "test.yaml:2: time.end",
         "expected a finite number, found '.inf'"},
        {kDomain + "gravity: [0, 0, -.Inf]\n", "test.yaml:2: gravity[2]",
         "expected a finite number, found '-.Inf'"},
        {kDomain + "fluid: {density: nan}\n", "test.yaml:2: fluid.density",
         "expected a finite number"},
        {kDomain + "fluid: {density: 1e999}\n", "test.yaml:2: fluid.density",
         "expected a number, found '1e999'"},
    });
}

TEST(SceneErrors, ValuesOutOfRange) {
    const std::string ball = "    - sphere: {center: [0.5, 0.5, 0.5], radius: 0.1}\n";
    expectAll({
        {"domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 0}\n", "test.yaml:1: domain.dx",
         "expected a number in (0, inf) m, found 0"},
        {"domain: {min: [0, 0, 0], max: [1, 1, 1], dx: -0.1}\n", "test.yaml:1: domain.dx",
         "found -0.1"},
        {"domain: {min: [0, 0, 0], max: [1, 0, 1], dx: 0.1}\n", "test.yaml:1: domain.max",
         "expected domain.max > domain.min on every axis, found max 0 <= min 0 along y"},
        {kDomain + "fluid: {density: -1000}\n", "test.yaml:2: fluid.density",
         "expected a number in (0, inf) kg/m^3, found -1000"},
        {kDomain + "solver: {cfl: 0}\n", "test.yaml:2: solver.cfl",
         "expected a number in (0, 10] cells, found 0"},
        {kDomain + "solver: {cfl: 10.5}\n", "test.yaml:2: solver.cfl",
         "expected a number in (0, 10] cells, found 10.5"},
        {kDomain + "solver: {flip_ratio: 1.5}\n", "test.yaml:2: solver.flip_ratio",
         "expected a number in [0, 1]"},
        {kDomain + "solver: {flip_ratio: -0.1}\n", "test.yaml:2: solver.flip_ratio", "found -0.1"},
        {kDomain + "fluid: {curvature: {fit_radius: 5}}\n",
         "test.yaml:2: fluid.curvature.fit_radius", "found 5"},
        {kDomain + "solver:\n  max_particles_per_cell: 16\n  min_particles_per_cell: 20\n",
         "test.yaml:4: solver.min_particles_per_cell",
         "expected min_particles_per_cell <= max_particles_per_cell, found 20 > 16"},
        {kDomain + "solver: {min_particles_per_cell: 3, max_particles_per_cell: 2}\n",
         "test.yaml:2: solver.min_particles_per_cell",
         "expected min_particles_per_cell <= max_particles_per_cell, found 3 > 2"},
        {kDomain + "solver: {particles_per_cell: 40}\n", "test.yaml:2: solver.particles_per_cell",
         "expected a value within [min_particles_per_cell, max_particles_per_cell] = [0, 16], "
         "found 40"},
        {kDomain + "solver: {particle_search_radius: 0.5}\n",
         "test.yaml:2: solver.particle_search_radius",
         "expected particle_search_radius >= particle_radius, found 0.5 < 1"},
        {kDomain + "solver: {pressure_rtol: 1}\n", "test.yaml:2: solver.pressure_rtol",
         "expected a number in (0, 1)"},
        {kDomain + "solver: {max_substeps: 0}\n", "test.yaml:2: solver.max_substeps",
         "expected an integer in [1, inf), found 0"},
        {kDomain + kBodies + ball + "    - sphere: {center: [0.5, 0.5, 0.5], radius: 0}\n",
         "test.yaml:5: fluid.bodies[1].sphere.radius", "expected a number in (0, inf) m, found 0"},
        {kDomain + kBodies + "    - box: {min: [0, 0.5, 0], max: [1, 0.2, 1]}\n",
         "test.yaml:4: fluid.bodies[0].box.max",
         "expected max > min on every axis, found max 0.2 <= min 0.5 along y"},
        {kDomain + "colliders:\n  - sphere: {center: [0, 0, 0], radius: -1}\n",
         "test.yaml:3: colliders[0].sphere.radius", "expected a number in (0, inf) m, found -1"},
        {kDomain + "colliders:\n  - half_space: {point: [0, 0, 0], normal: [0, 0, 0]}\n",
         "test.yaml:3: colliders[0].half_space.normal",
         "expected a non-zero normal, found [0, 0, 0]"},
        {kDomain + "time: {fps: 0}\n", "test.yaml:2: time.fps",
         "expected a number in (0, inf) 1/s, found 0"},
        {kDomain + "time: {end: -1}\n", "test.yaml:2: time.end",
         "expected a number in [0, inf) s, found -1"},
        {kDomain + "output: {every: 0}\n", "test.yaml:2: output.every",
         "expected an integer in [1, inf), found 0"},
    });
    // The limits themselves are allowed.
    EXPECT_NO_THROW(loadSceneFromString(
        kDomain + "solver: {cfl: 10, flip_ratio: 1}\ntime: {end: 0}\n", "t.yaml"));
}

TEST(SceneErrors, MissingRequiredKeys) {
    expectAll({
        {"", "test.yaml:1: domain", "missing required key (expected a map: the simulation box"},
        {"time: {end: 1}\n", "test.yaml:1: domain", "missing required key"},
        {"domain: {max: [1, 1, 1], dx: 0.1}\n", "test.yaml:1: domain.min",
         "missing required key (expected a vec3 [x, y, z] of 3 numbers in m: lower corner of the "
         "domain)"},
        {"domain: {min: [0, 0, 0], dx: 0.1}\n", "test.yaml:1: domain.max", "missing required key"},
        {"# a comment\ndomain:\n  min: [0, 0, 0]\n  max: [1, 1, 1]\n", "test.yaml:2: domain.dx",
         "missing required key (expected a number in m: cell size)"},
        {kDomain + kBodies + "    - sphere: {center: [0.5, 0.5, 0.5]}\n",
         "test.yaml:4: fluid.bodies[0].sphere.radius", "missing required key"},
        {kDomain + "colliders:\n  - box:\n      min: [0, 0, 0]\n",
         "test.yaml:3: colliders[0].box.max", "missing required key"},
        {kDomain + "colliders:\n  - half_space: {point: [0, 0, 0]}\n",
         "test.yaml:3: colliders[0].half_space.normal", "missing required key"},
    });
}

TEST(SceneErrors, ListElementsNeedExactlyOneShapeKey) {
    expectAll({
        {kDomain + "colliders:\n  - {}\n", "test.yaml:3: colliders[0]",
         "expected exactly one shape key (box | sphere | half_space | mesh), found none"},
        {kDomain + kBodies +
             "    - box: {min: [0, 0, 0], max: [1, 1, 1]}\n      sphere: {center: [0, 0, 0], "
             "radius: 1}\n",
         "test.yaml:4: fluid.bodies[0]",
         "expected exactly one shape key (box | sphere), found box, sphere"},
        {kDomain + "colliders:\n  - sphere\n", "test.yaml:3: colliders[0]",
         "expected a map with exactly one shape key (box | sphere | half_space | mesh), found "
         "'sphere'"},
    });
}

TEST(SceneErrors, YamlSyntax) {
    expectAll({
        {kDomain + "time:\n  end: [1, 2\n", "test.yaml:3: YAML syntax error",
         "end of sequence flow not found"},
        {kDomain + "solver: {cfl: 1", "test.yaml:2: YAML syntax error",
         "end of map flow not found"},
        {kDomain + "foo: bar: baz\n", "test.yaml:2: YAML syntax error", "illegal map value"},
        {kDomain + "time:\n  end: 1\n fps: 2\n", "test.yaml:4: YAML syntax error",
         "end of map not found"},
        {kDomain + "---\ntime: {end: 1}\n", "test.yaml:3:", "expected one YAML document, found 2"},
    });
}

TEST(SceneErrors, BodiesMustOverlapTheDomain) {
    const std::string ball = "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}\n";
    expectAll({
        {kDomain + kBodies + ball + "    - sphere: {center: [3, 0.5, 0.5], radius: 0.5}\n",
         "test.yaml:5: fluid.bodies[1].sphere",
         "the fluid body lies entirely outside the domain [0, 0, 0] .. [1, 1, 1]"},
        // Its bounding box overlaps the corner, the ball does not.
        {kDomain + kBodies + "    - sphere: {center: [1.3, 1.3, 0.5], radius: 0.4}\n",
         "test.yaml:4: fluid.bodies[0].sphere", "lies entirely outside the domain"},
        {kDomain + kBodies + "    - box: {min: [1, 0, 0], max: [2, 1, 1]}\n",
         "test.yaml:4: fluid.bodies[0].box", "lies entirely outside the domain"},
    });
    EXPECT_NO_THROW(loadSceneFromString(
        kDomain + kBodies + "    - sphere: {center: [1.3, 1.3, 0.5], radius: 0.5}\n", "t"));
}

TEST(SceneErrors, MemoryAndIndexLimits) {
    // 10^18 fluid cells x (8 x 72 + 400) bytes = 9.09e11 GiB: more than any machine has.
    std::string m = errorOf("domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 1e-6}\n" + kBodies +
                            "    - box: {min: [0, 0, 0], max: [1, 1, 1]}\n");
    EXPECT_TRUE(
        contains(m, "test.yaml:1: domain.dx: the run needs about 9.09e+11 GiB (1e+18 fluid cells"));
    EXPECT_TRUE(contains(m, "GiB of physical memory"));
    const std::string tiny = kBodies + "    - box: {min: [0, 0, 0], max: [1e-6, 1e-6, 1e-6]}\n";
    m = errorOf("domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 1e-7}\n" + tiny);
    EXPECT_TRUE(contains(m,
                         "test.yaml:1: domain.dx: the domain is 10000000 cells along x, more than "
                         "the index limit 2^20"));
    m = errorOf("domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 6.103515625e-05}\n" +
                tiny);  // 2^14 per axis
    EXPECT_TRUE(contains(
        m, "test.yaml:1: domain.dx: the domain has 4.4e+12 cells, more than the index limit 2^40"));
    m = errorOf(kDomain + tiny, {"domain.dx=1e-7"});
    EXPECT_TRUE(contains(m, "test.yaml: --set domain.dx=1e-7: domain.dx: the domain is"));
}

TEST(SceneErrors, FilesThatCannotBeRead) {
    const auto dir = std::filesystem::temp_directory_path() / "capillary_test_scene_errors";
    std::filesystem::create_directories(dir);
    auto messageOf = [](const std::string& path) -> std::string {
        try {
            loadScene(path);
        } catch (const Error& e) {
            return e.what();
        }
        return "(no error)";
    };
    const std::string missing = (dir / "missing.yaml").string();
    EXPECT_TRUE(contains(messageOf(missing),
                         missing + ": cannot open the scene file: No such file or directory"));
    EXPECT_TRUE(contains(messageOf(dir.string()),
                         dir.string() + ": cannot read the scene file: it is a directory"));
    const std::string broken = (dir / "broken.yaml").string();
    std::ofstream(broken) << kDomain << "solver: {cfl: 1\n";
    EXPECT_TRUE(contains(messageOf(broken), broken + ":"));
    EXPECT_TRUE(contains(messageOf(broken), "YAML syntax error"));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace capillary
