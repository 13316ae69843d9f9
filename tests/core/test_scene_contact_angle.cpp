// Scene keys of the contact-angle stage: a collider's contact_angle and
// fluid.contact_extrapolation.
#include "scene_test_util.h"

namespace capillary {
namespace {

TEST(SceneContactAngle, AbsentMeansNoExtrapolation) {
    const Scene s = loadSceneFromString(
        test::kDomain + "colliders:\n  - box: {min: [0, 0, 0], max: [1, 0.2, 1]}\n", "test.yaml");
    ASSERT_EQ(s.colliders.size(), 1u);
    EXPECT_FALSE(s.colliders[0].contactAngleDegrees.has_value());
    EXPECT_EQ(s.fluid.contactExtrapolation.depthVoxels, 4.0);
    EXPECT_EQ(s.fluid.contactExtrapolation.smoothingIterations, 0);
    EXPECT_EQ(s.fluid.contactExtrapolation.smoothingBandVoxels, 2.0);
    EXPECT_EQ(s.fluid.contactExtrapolation.ghostOffsetVoxels, 0.5);
}

TEST(SceneContactAngle, ReadsEveryShapeAndTheStageParameters) {
    const Scene s = loadSceneFromString(test::kDomain + R"(fluid:
  contact_extrapolation: {depth: 3, smoothing_iterations: 1, smoothing_band: 1.5, ghost_offset: 0}
colliders:
  - box: {min: [0, 0, 0], max: [1, 0.2, 1], contact_angle: 45}
  - sphere: {center: [0.5, 0.5, 0.5], radius: 0.1, contact_angle: 0}
  - half_space: {point: [0, 0, 0], normal: [0, 1, 0], contact_angle: 120}
)",
                                        "test.yaml");
    ASSERT_EQ(s.colliders.size(), 3u);
    EXPECT_EQ(*s.colliders[0].contactAngleDegrees, 45.0);
    EXPECT_EQ(*s.colliders[1].contactAngleDegrees, 0.0);
    EXPECT_EQ(*s.colliders[2].contactAngleDegrees, 120.0);
    EXPECT_EQ(s.fluid.contactExtrapolation.depthVoxels, 3.0);
    EXPECT_EQ(s.fluid.contactExtrapolation.smoothingIterations, 1);
    EXPECT_EQ(s.fluid.contactExtrapolation.smoothingBandVoxels, 1.5);
    EXPECT_EQ(s.fluid.contactExtrapolation.ghostOffsetVoxels, 0.0);
}

TEST(SceneContactAngle, RejectsAnglesOutsideZeroToHundredEighty) {
    EXPECT_SCENE_ERROR(
        test::kDomain +
            "colliders:\n  - box: {min: [0, 0, 0], max: [1, 0.2, 1], contact_angle: 190}\n",
        "test.yaml:3: colliders[0].box.contact_angle", "190");
    EXPECT_SCENE_ERROR(
        test::kDomain +
            "colliders:\n  - box: {min: [0, 0, 0], max: [1, 0.2, 1], contact_angle: -5}\n",
        "test.yaml:3: colliders[0].box.contact_angle", "-5");
    EXPECT_SCENE_ERROR(test::kDomain + "fluid:\n  contact_extrapolation: {depth: 0}\n",
                       "test.yaml:3: fluid.contact_extrapolation.depth", "0");
    EXPECT_SCENE_ERROR(test::kDomain + "fluid:\n  contact_extrapolation: {ghost_offset: -0.1}\n",
                       "test.yaml:3: fluid.contact_extrapolation.ghost_offset", "-0.1");
}

TEST(SceneContactAngle, ReadsRegionsAndTheVertexFile) {
    const Scene s = loadSceneFromString(test::kDomain + R"(colliders:
  - box:
      min: [0, 0, 0]
      max: [1, 0.2, 1]
      contact_angle: 80
      contact_angle_regions:
        - sphere: {center: [0.5, 0.2, 0.5], radius: 0.1, contact_angle: 20}
        - box: {min: [0, 0, 0], max: [0.3, 0.3, 0.3], contact_angle: 110}
  - mesh: {file: head.off, contact_angle: 45, contact_angle_vertices: angles/head.txt}
)",
                                        "cases/face/scene.yaml");
    ASSERT_EQ(s.colliders.size(), 2u);
    const auto& r = s.colliders[0].contactAngleRegions;
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].name, "colliders[0].box.contact_angle_regions[0].sphere");
    EXPECT_EQ(r[0].shape.kind, ShapeKind::Sphere);
    EXPECT_EQ(r[0].degrees, 20.0);
    EXPECT_EQ(r[1].shape.kind, ShapeKind::Box);
    EXPECT_EQ(r[1].degrees, 110.0);
    EXPECT_TRUE(s.colliders[0].contactAngleVertices.empty());
    EXPECT_EQ(s.colliders[1].contactAngleVertices,
              "cases/face/angles/head.txt");  // relative to the scene
}

TEST(SceneContactAngle, RejectsRegionsWithoutTheirAngleOrTheCollidersAngle) {
    EXPECT_SCENE_ERROR(test::kDomain + R"(colliders:
  - box: {min: [0, 0, 0], max: [1, 0.2, 1],
          contact_angle_regions: [{sphere: {center: [0, 0, 0], radius: 0.1, contact_angle: 20}}]}
)",
                       "colliders[0].box.contact_angle_regions",
                       "expected the collider's contact_angle too");
    EXPECT_SCENE_ERROR(test::kDomain + R"(colliders:
  - box: {min: [0, 0, 0], max: [1, 0.2, 1], contact_angle: 90,
          contact_angle_regions: [{sphere: {center: [0, 0, 0], radius: 0.1}}]}
)",
                       "colliders[0].box.contact_angle_regions[0].sphere", "contact_angle");
    EXPECT_SCENE_ERROR(test::kDomain + R"(colliders:
  - box: {min: [0, 0, 0], max: [1, 0.2, 1], contact_angle: 90,
          contact_angle_regions: [{box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1], contact_angle: 200}}]}
)",
                       "colliders[0].box.contact_angle_regions[0].box.contact_angle", "200");
    EXPECT_SCENE_ERROR(test::kDomain + R"(colliders:
  - box: {min: [0, 0, 0], max: [1, 0.2, 1], contact_angle: 90,
          contact_angle_regions: [{box: {min: [0, 0, 0], max: [-0.1, 0.1, 0.1], contact_angle: 20}}]}
)",
                       "colliders[0].box.contact_angle_regions[0].box", "max > min");
    // A vertex file is a mesh's: a box has no vertices.
    EXPECT_SCENE_ERROR(test::kDomain + R"(colliders:
  - box: {min: [0, 0, 0], max: [1, 0.2, 1], contact_angle: 90, contact_angle_vertices: a.txt}
)",
                       "colliders[0].box", "contact_angle_vertices");
    EXPECT_SCENE_ERROR(
        test::kDomain + "colliders:\n  - mesh: {file: head.off, contact_angle_vertices: a.txt}\n",
        "colliders[0].mesh.contact_angle_vertices", "expected the collider's contact_angle too");
}

}  // namespace
}  // namespace capillary
