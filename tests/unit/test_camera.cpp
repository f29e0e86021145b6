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

// Where a world point lands on a viewport of `height` pixels (square), in pixels from the
// top-left corner.
glm::vec2 screenPosition(const FlyCamera& camera, const glm::vec3& point, float height) {
    const glm::vec4 clip = camera.projection(1.0f) * camera.view() * glm::vec4(point, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x + 1.0f) * 0.5f * height, (1.0f - ndc.y) * 0.5f * height};
}

Bounds boxOfSize(float size) {
    return {glm::vec3(-0.5f * size) + glm::vec3(size, 0, 0),
            glm::vec3(0.5f * size) + glm::vec3(size, 0, 0)};
}

TEST(OrbitControl, OrbitingKeepsTheTargetCentredAtTheSameDistance) {
    FlyCamera camera;
    camera.frame(boxOfSize(2.0f), glm::radians(50.0f));
    OrbitControl orbit;
    orbit.reset(camera, boxOfSize(2.0f), boxOfSize(2.0f).center());
    const float distance = glm::length(camera.position - orbit.target);
    orbit.orbit(camera, {120.0f, -40.0f});
    EXPECT_NEAR(glm::length(camera.position - orbit.target), distance, 1e-4f);
    expectNear(camera.forward(), glm::normalize(orbit.target - camera.position), 1e-5f);
    expectNear(glm::vec3(screenPosition(camera, orbit.target, 600.0f), 0.0f), {300, 300, 0}, 1e-2f);
    // Dragging right turns the camera's view direction to the right (the model turns with
    // the mouse): yaw grows by the drag times the rate.
    FlyCamera before = camera;
    orbit.orbit(camera, {10.0f, 0.0f});
    EXPECT_NEAR(camera.yaw - before.yaw, 10.0f * OrbitControl::kRadiansPerPixel, 1e-6f);
}

TEST(OrbitControl, ZoomScalesWithTheDistanceSoEveryUnitFeelsTheSame) {
    for (const float size : {2.0f, 0.002f, 2000.0f}) {
        SCOPED_TRACE(size);
        FlyCamera camera;
        camera.frame(boxOfSize(size), glm::radians(50.0f));
        OrbitControl orbit;
        orbit.reset(camera, boxOfSize(size), boxOfSize(size).center());
        const float distance = orbit.distance;
        orbit.zoom(camera, 2.0f);
        EXPECT_NEAR(orbit.distance / distance, 0.85f * 0.85f, 1e-5f);
        EXPECT_NEAR(glm::length(camera.position - orbit.target) / distance, 0.85f * 0.85f, 1e-4f);
        orbit.zoom(camera, -2.0f);
        EXPECT_NEAR(orbit.distance / distance, 1.0f, 1e-5f);
        // Zooming in without end stops short of the target.
        orbit.zoom(camera, 1000.0f);
        EXPECT_GT(orbit.distance, 0.0f);
        EXPECT_GE(orbit.distance, orbit.minDistance);
        EXPECT_LT(orbit.distance, 0.01f * size);
    }
}

TEST(OrbitControl, PanningMovesThePointUnderTheCursorWithIt) {
    for (const float size : {2.0f, 0.002f}) {
        SCOPED_TRACE(size);
        FlyCamera camera;
        camera.frame(boxOfSize(size), glm::radians(50.0f));
        OrbitControl orbit;
        orbit.reset(camera, boxOfSize(size), boxOfSize(size).center());
        const glm::vec3 point = orbit.target;  // under the cursor at the centre
        const glm::vec3 before = camera.position;
        orbit.pan(camera, {30.0f, -20.0f}, 600.0f);
        // The camera and the target moved together; the point now lies 30 px right and 20 px
        // up of the centre, where the cursor went.
        expectNear(camera.position - before, orbit.target - point, 1e-6f * size);
        const glm::vec2 shown = screenPosition(camera, point, 600.0f);
        EXPECT_NEAR(shown.x, 330.0f, 0.05f);
        EXPECT_NEAR(shown.y, 280.0f, 0.05f);
    }
}

TEST(OrbitControl, FlyMotionCarriesTheTargetAndFFramesTheModelAgain) {
    const Bounds bounds = boxOfSize(4.0f);
    FlyCamera camera;
    camera.frame(bounds, glm::radians(50.0f));
    const FlyCamera framed = camera;
    OrbitControl orbit;
    orbit.reset(camera, bounds, bounds.center());
    CameraControls controls;
    controls.right = 1.0f;
    camera.update(controls, 0.5f);
    orbit.follow(camera);
    expectNear(orbit.target - bounds.center(), camera.position - framed.position, 1e-4f);
    orbit.orbit(camera, {50.0f, 25.0f});
    orbit.zoom(camera, 3.0f);
    orbit.frameAll(camera, bounds);
    expectNear(camera.position, framed.position, 1e-4f);
    expectNear(orbit.target, bounds.center(), 1e-6f);
    EXPECT_NEAR(camera.yaw, framed.yaw, 1e-5f);
    EXPECT_NEAR(camera.pitch, framed.pitch, 1e-5f);
}

}  // namespace
}  // namespace shadelab
