#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "app/camera.hpp"

namespace shadelab {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(FlyCamera, MotionDependsOnElapsedTimeNotOnFrameCount) {
    FlyCamera one;
    one.lookAt({1, 2, 3}, {-2, 0, -5});
    FlyCamera ten = one;
    CameraControls controls;
    controls.forward = 1;
    controls.right = -1;
    controls.up = 1;
    controls.fast = true;
    one.update(controls, 0.1f);
    for (int i = 0; i < 10; ++i) {
        ten.update(controls, 0.01f);
    }
    expectNear(one.position, ten.position, 1e-5f);
    // And it did move: speed * fast factor * 0.1 s along a unit-length combination.
    EXPECT_GT(glm::length(one.position - glm::vec3(1, 2, 3)), 1.0f);
}

TEST(FlyCamera, ForwardIsTheDirectionLookedAt) {
    FlyCamera camera;
    camera.lookAt({0, 0, 0}, {3, 4, 0});
    expectNear(camera.forward(), glm::normalize(glm::vec3(3, 4, 0)), 1e-6f);
    camera.lookAt({1, 1, 1}, {1, 1, -4});
    expectNear(camera.forward(), {0, 0, -1}, 1e-6f);
}

TEST(FlyCamera, SpeedModifiersScaleMotion) {
    FlyCamera base;
    base.speed = 2.0f;
    FlyCamera fast = base;
    FlyCamera slow = base;
    CameraControls controls;
    controls.forward = 1;
    base.update(controls, 1.0f);
    controls.fast = true;
    fast.update(controls, 1.0f);
    controls.fast = false;
    controls.slow = true;
    slow.update(controls, 1.0f);
    const float baseDistance = glm::length(base.position - glm::vec3(0, 0, 5));
    EXPECT_NEAR(baseDistance, 2.0f, 1e-5f);
    EXPECT_NEAR(glm::length(fast.position - glm::vec3(0, 0, 5)), 2.0f * FlyCamera::kFastFactor,
                1e-4f);
    EXPECT_NEAR(glm::length(slow.position - glm::vec3(0, 0, 5)), 2.0f * FlyCamera::kSlowFactor,
                1e-5f);
}

TEST(FlyCamera, PitchIsClampedShortOfTheVertical) {
    FlyCamera camera;
    CameraControls controls;
    controls.look = {0.0f, -1e6f};  // mouse far up
    camera.update(controls, 0.016f);
    EXPECT_LT(camera.pitch, glm::radians(89.5f));
    EXPECT_GT(camera.forward().y, 0.99f);
}

TEST(FlyCamera, FramingKeepsTheSceneCentreInTheMiddleOfTheView) {
    FlyCamera camera;
    Bounds bounds{{-10, 0, -6}, {10, 2, 6}};
    camera.frame(bounds, glm::radians(50.0f));
    const glm::vec4 clip =
        camera.projection(16.0f / 9.0f) * camera.view() * glm::vec4(bounds.center(), 1.0f);
    EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-5f);
    EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-5f);
    EXPECT_GT(clip.w, camera.nearPlane);
}

}  // namespace
}  // namespace shadelab
