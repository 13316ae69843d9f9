// Mesh colliders in a scene: the keys are read into MeshSource (files relative to the
// scene file), the optional sequence stays off unless given, and what the scene alone
// can get wrong (sequence and keyframes together, frames out of order, keyframe times
// that do not increase, a zero rotation axis) fails naming the key. The files
// themselves are checked when they are read (tests/geometry, tests/cli).
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace capillary {
namespace {

using test::kDomain;

const std::string kBody = "fluid:\n  bodies:\n    - box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}\n";

Scene load(const std::string& colliders, const std::string& source = "scenes/a/scene.yaml") {
    return loadSceneFromString(kDomain + kBody + "colliders:\n" + colliders, source);
}

TEST(SceneMeshes, StaticMeshDefaultsAndPathRelativeToTheScene) {
    const Scene s =
        load("  - mesh: {file: ../meshes/head.off, scale: 0.0138, offset: [0.1, 0.2, 0.3]}\n");
    ASSERT_EQ(s.colliders.size(), 1u);
    const Collider& c = s.colliders[0];
    EXPECT_TRUE(c.isMesh);
    EXPECT_EQ(c.name, "colliders[0].mesh");
    EXPECT_EQ(c.mesh.file, "scenes/meshes/head.off");
    EXPECT_DOUBLE_EQ(c.mesh.scale, 0.0138);
    EXPECT_DOUBLE_EQ(c.mesh.offset[2], 0.3);
    EXPECT_FALSE(c.mesh.isSequence);
    EXPECT_TRUE(c.mesh.keyframes.empty());
    EXPECT_DOUBLE_EQ(c.roughness.viscosityMultiplier, 1.0);
    // An absolute path is kept as it is.
    EXPECT_EQ(load("  - mesh: {file: /data/head.off}\n").colliders[0].mesh.file, "/data/head.off");
}

TEST(SceneMeshes, SequenceAndKeyframes) {
    const Scene a =
        load("  - mesh: {file: 'head.%04d.obj', sequence: {first: 3, last: 9, fps: 30}}\n");
    EXPECT_TRUE(a.colliders[0].mesh.isSequence);
    EXPECT_EQ(a.colliders[0].mesh.sequence.first, 3);
    EXPECT_EQ(a.colliders[0].mesh.sequence.last, 9);
    EXPECT_DOUBLE_EQ(a.colliders[0].mesh.sequence.fps, 30);
    const Scene b = load(
        "  - mesh:\n      file: box.off\n      pivot: [1, 2, 3]\n      keyframes:\n"
        "        - {time: 0}\n"
        "        - {time: 0.5, translation: [0.1, 0, 0], rotation_axis: [0, 2, 0], "
        "rotation_degrees: 90}\n");
    const MeshSource& m = b.colliders[0].mesh;
    ASSERT_EQ(m.keyframes.size(), 2u);
    EXPECT_DOUBLE_EQ(m.keyframes[1].time, 0.5);
    EXPECT_DOUBLE_EQ(m.keyframes[1].translation[0], 0.1);
    EXPECT_DOUBLE_EQ(m.keyframes[1].rotationAxis[1], 1.0);  // normalised
    EXPECT_DOUBLE_EQ(m.keyframes[1].rotationDegrees, 90);
    EXPECT_DOUBLE_EQ(m.keyframes[0].rotationDegrees, 0);
    EXPECT_DOUBLE_EQ(m.pivot[2], 3);
}

TEST(SceneMeshes, BadMeshKeysNameTheKey) {
    auto error = [](const std::string& colliders) {
        return test::errorOf(kDomain + kBody + "colliders:\n" + colliders);
    };
    EXPECT_TRUE(test::contains(error("  - mesh: {scale: 2}\n"),
                               "colliders[0].mesh.file: missing required key"));
    EXPECT_TRUE(
        test::contains(error("  - mesh: {file: a.obj, scale: 0}\n"), "colliders[0].mesh.scale"));
    EXPECT_TRUE(test::contains(error("  - mesh: {file: a.obj, sequence: {first: 4, last: 2}}\n"),
                               "colliders[0].mesh.sequence.last: expected last >= first"));
    EXPECT_TRUE(test::contains(error("  - mesh: {file: a.obj, sequence: {first: 4}}\n"),
                               "colliders[0].mesh.sequence.last: missing required key"));
    EXPECT_TRUE(test::contains(
        error("  - mesh: {file: a.obj, sequence: {first: 1, last: 2}, keyframes: [{time: 0}]}\n"),
        "expected either a sequence or keyframes"));
    EXPECT_TRUE(
        test::contains(error("  - mesh: {file: a.obj, keyframes: [{time: 1}, {time: 1}]}\n"),
                       "colliders[0].mesh.keyframes[1].time: expected keyframe times to increase"));
    EXPECT_TRUE(test::contains(
        error("  - mesh: {file: a.obj, keyframes: [{time: 0, rotation_axis: [0, 0, 0]}]}\n"),
        "colliders[0].mesh.keyframes[0].rotation_axis: expected a non-zero axis"));
    EXPECT_TRUE(test::contains(error("  - mesh: {file: a.obj, keyframes: [{time: 0, spin: 1}]}\n"),
                               "unknown key 'colliders[0].mesh.keyframes[0].spin'"));
    EXPECT_TRUE(test::contains(error("  - mesh: {file: a.obj, keyframes: [3]}\n"),
                               "colliders[0].mesh.keyframes[0]: expected a rigid pose (a map)"));
}

}  // namespace
}  // namespace capillary
