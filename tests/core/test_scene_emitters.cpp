// Scene keys of fluid emitters (fluid.emitters, particles/emitters.h): the values, the
// defaults, overrides, the resolved YAML, the help, and every error with its key and line.
#include "scene_test_util.h"

#include "capillary/core/scene.h"

#include <gtest/gtest.h>

#include <sstream>

namespace capillary {
namespace {

using test::contains;
using test::errorOf;
using test::kDomain;

const std::string kEmitters = "fluid:\n  emitters:\n";  // lines 2-3 after kDomain

TEST(SceneEmitters, ReadsEveryValue) {
    const Scene s = loadSceneFromString(
        kDomain + kEmitters +
            "    - box: {min: [0.1, 0.8, 0.2], max: [0.3, 0.9, 0.4], velocity: [0, -1, 0.5],\n"
            "           start: 0.25, end: 0.75, rate: 2.5e-4}\n"
            "    - sphere: {center: [0.5, 0.5, 0.5], radius: 0.1, velocity: [1, 0, 0],\n"
            "              start: 1, end: 2, rate: 1e-3}\n",
        "e.yaml");
    ASSERT_EQ(s.fluid.emitters.size(), 2u);
    const FluidEmitter &b = s.fluid.emitters[0], &p = s.fluid.emitters[1];
    EXPECT_EQ(b.name, "fluid.emitters[0].box");
    EXPECT_EQ(b.shape.kind, ShapeKind::Box);
    EXPECT_EQ(b.shape.min, (Vec3d{0.1, 0.8, 0.2}));
    EXPECT_EQ(b.shape.max, (Vec3d{0.3, 0.9, 0.4}));
    EXPECT_EQ(b.velocity, (Vec3d{0, -1, 0.5}));
    EXPECT_EQ(b.start, 0.25);
    EXPECT_EQ(b.end, 0.75);
    EXPECT_EQ(b.rate, 2.5e-4);
    EXPECT_EQ(p.name, "fluid.emitters[1].sphere");
    EXPECT_EQ(p.shape.kind, ShapeKind::Sphere);
    EXPECT_EQ(p.shape.center, (Vec3d{0.5, 0.5, 0.5}));
    EXPECT_EQ(p.shape.radius, 0.1);
    EXPECT_EQ(p.velocity, (Vec3d{1, 0, 0}));
    EXPECT_EQ(p.start, 1);
    EXPECT_EQ(p.end, 2);
    EXPECT_EQ(p.rate, 1e-3);
    EXPECT_TRUE(s.fluid.bodies.empty());
}

TEST(SceneEmitters, Defaults) {
    const Scene none = loadSceneFromString(kDomain, "none.yaml");
    EXPECT_TRUE(none.fluid.emitters.empty());
    EXPECT_TRUE(contains(none.resolvedYaml, "emitters: []")) << none.resolvedYaml;

    const Scene s = loadSceneFromString(
        kDomain + kEmitters + "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: 1e-6}\n",
        "e.yaml");
    ASSERT_EQ(s.fluid.emitters.size(), 1u);
    const FluidEmitter& e = s.fluid.emitters[0];
    EXPECT_EQ(e.velocity, (Vec3d{0, 0, 0}));
    EXPECT_EQ(e.start, 0);
    EXPECT_EQ(e.end, 1e9);  // effectively never
    EXPECT_EQ(e.rate, 1e-6);
    for (const char* key : {"emitters:", "start: 0", "end: 1e9", "rate: 1e-6"})
        EXPECT_TRUE(contains(s.resolvedYaml, key)) << s.resolvedYaml;
    // The resolved scene loads to the same emitters.
    const Scene r = loadSceneFromString(s.resolvedYaml, "resolved.yaml");
    ASSERT_EQ(r.fluid.emitters.size(), 1u);
    EXPECT_EQ(r.fluid.emitters[0].shape.max, e.shape.max);
    EXPECT_EQ(r.fluid.emitters[0].end, e.end);
    EXPECT_EQ(r.fluid.emitters[0].rate, e.rate);
}

TEST(SceneEmitters, Overrides) {
    const std::string yaml =
        kDomain + kEmitters + "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: 1e-6}\n";
    const Scene s = loadSceneFromString(
        yaml, "e.yaml",
        {"fluid.emitters.0.box.rate=3e-6", "fluid.emitters.0.box.end=0.5",
         "fluid.emitters.1.sphere={center: [0.5, 0.5, 0.5], radius: 0.1, rate: 2e-6}"});
    ASSERT_EQ(s.fluid.emitters.size(), 2u);
    EXPECT_EQ(s.fluid.emitters[0].rate, 3e-6);
    EXPECT_EQ(s.fluid.emitters[0].end, 0.5);
    EXPECT_EQ(s.fluid.emitters[1].shape.kind, ShapeKind::Sphere);
    EXPECT_EQ(s.fluid.emitters[1].rate, 2e-6);
    EXPECT_TRUE(
        contains(errorOf(yaml, {"fluid.emitters.0.box.rate=0"}),
                 "test.yaml: --set fluid.emitters.0.box.rate=0: fluid.emitters[0].box.rate: "
                 "expected a number in (0, inf) m^3/s, found 0"));
}

TEST(SceneEmitters, SchemaHelpListsTheKeys) {
    const std::string help = sceneSchemaHelp();
    std::istringstream lines(help);
    std::string line, rate, end, list;
    while (std::getline(lines, line)) {
        if (line.rfind("fluid.emitters[].box.rate ", 0) == 0) rate = line;
        if (line.rfind("fluid.emitters[].sphere.end ", 0) == 0) end = line;
        if (line.rfind("fluid.emitters ", 0) == 0) list = line;
    }
    for (const char* part : {"number", "m^3/s", "required", "(0, inf)"})
        EXPECT_TRUE(contains(rate, part));
    for (const char* part : {"number", " s ", "1e9", "[0, inf)", "never"})
        EXPECT_TRUE(contains(end, part));
    EXPECT_TRUE(contains(list, "box|sphere"));
}

TEST(SceneEmitters, Errors) {
    struct Case {
        std::string yaml, where, what;
    };
    const std::vector<Case> cases = {
        // end before start; the message names the key the user gave.
        {kDomain + kEmitters +
             "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: 1e-6, start: 0.5, end: "
             "0.25}\n",
         "test.yaml:4: fluid.emitters[0].box.end",
         "expected end >= start, found end 0.25 < start 0.5"},
        {kDomain + kEmitters +
             "    - sphere: {center: [0.5, 0.5, 0.5], radius: 0.1, rate: 1e-6,\n"
             "              start: 2e9}\n",
         "test.yaml:5: fluid.emitters[0].sphere.start",
         "expected end >= start, found end 1000000000 < start 2000000000"},
        // Entirely outside the domain [0, 1]^3 (the ball's bounding box touches it, the ball not).
        {kDomain + kEmitters + "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: 1e-6}\n" +
             "    - box: {min: [1.5, 0, 0], max: [2, 1, 1], rate: 1e-6}\n",
         "test.yaml:5: fluid.emitters[1].box",
         "the emitter lies entirely outside the domain [0, 0, 0] .. [1, 1, 1]"},
        {kDomain + kEmitters + "    - sphere: {center: [1.3, 1.3, 0.5], radius: 0.4, rate: 1e-6}\n",
         "test.yaml:4: fluid.emitters[0].sphere", "lies entirely outside the domain"},
        // A box's min must be below its max.
        {kDomain + kEmitters + "    - box: {min: [0, 0.5, 0], max: [0.5, 0.5, 0.5], rate: 1e-6}\n",
         "test.yaml:4: fluid.emitters[0].box.max",
         "expected max > min on every axis, found max 0.5 <= min 0.5 along y"},
        // The rate is required and positive.
        {kDomain + kEmitters + "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}\n",
         "test.yaml:4: fluid.emitters[0].box.rate",
         "missing required key (expected a number in m^3/s: volume of liquid added per second"},
        {kDomain + kEmitters + "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: -1}\n",
         "test.yaml:4: fluid.emitters[0].box.rate",
         "expected a number in (0, inf) m^3/s, found -1"},
        {kDomain + kEmitters +
             "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: 1e-6, end: .inf}\n",
         "test.yaml:4: fluid.emitters[0].box.end", "expected a finite number"},
        {kDomain + kEmitters +
             "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: 1e-6, start: -1}\n",
         "test.yaml:4: fluid.emitters[0].box.start", "expected a number in [0, inf) s, found -1"},
        // Shapes: exactly one of box | sphere, no unknown keys.
        {kDomain + kEmitters + "    - half_space: {point: [0, 0, 0], normal: [0, 1, 0]}\n",
         "test.yaml:4:", "unknown key 'fluid.emitters[0].half_space'"},
        {kDomain + kEmitters + "    - {}\n", "test.yaml:4: fluid.emitters[0]",
         "expected exactly one shape key (box | sphere), found none"},
        {kDomain + kEmitters +
             "    - sphere: {center: [0.5, 0.5, 0.5], radius: 0.1, rate: 1e-6, flow: 2}\n",
         "test.yaml:4:", "unknown key 'fluid.emitters[0].sphere.flow'"},
        {kDomain + kEmitters + "    - sphere: {center: [0.5, 0.5, 0.5], rate: 1e-6}\n",
         "test.yaml:4: fluid.emitters[0].sphere.radius", "missing required key"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.yaml);
        EXPECT_SCENE_ERROR(c.yaml, c.where, c.what);
    }
    // end == start emits nothing but is allowed; so is an emitter half outside the domain.
    EXPECT_NO_THROW(loadSceneFromString(kDomain + kEmitters +
                                            "    - box: {min: [0.5, 0.5, 0.5], max: [1.5, 1.5, "
                                            "1.5], rate: 1e-6, start: 1, end: 1}\n",
                                        "t.yaml"));
}

TEST(SceneEmitters, EmittedVolumeCountsTowardsTheMemoryLimit) {
    // No bodies: 1 m^3/s for 1e6 s at dx = 1 mm is 1e15 cells, far beyond any machine.
    const std::string m =
        errorOf("domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 0.001}\ntime: {end: 1e6}\n" +
                kEmitters + "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: 1}\n");
    EXPECT_TRUE(contains(m, "test.yaml:1: domain.dx: the run needs about"));
    // The same emitter for a second: 1e9 cells x 976 B = 909 GiB, too. For 1 ms: 0.9 GiB.
    EXPECT_NO_THROW(loadSceneFromString(
        "domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 0.001}\ntime: {end: 1e-3}\n" + kEmitters +
            "    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5], rate: 1}\n",
        "t.yaml"));
}

}  // namespace
}  // namespace capillary
