// Models of any size up to the render range (1e16 units) are framed correctly. The view matrix
// was built from position + forward, which a float rounds for large positions: beyond about
// 1e6 units the camera looked past the model and the image was silently empty.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "app/camera.hpp"
#include "app/light_rig.hpp"

namespace shadelab {
namespace {

bool isFinite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

// Where `point` lands in normalised device coordinates.
glm::vec3 project(const FlyCamera& camera, const glm::vec3& point) {
    const glm::vec4 clip = camera.projection(4.0f / 3.0f) * camera.view() * glm::vec4(point, 1.0f);
    return glm::vec3(clip) / clip.w;
}

class LargeScenes : public ::testing::TestWithParam<float> {};

TEST_P(LargeScenes, FramingCentresTheModelAndStaysFinite) {
    const float size = GetParam();
    const Bounds bounds{glm::vec3(-size), glm::vec3(size)};
    for (const float fov : {1.0f, 50.0f, 170.0f}) {
        SCOPED_TRACE(fov);
        FlyCamera camera;
        camera.frame(bounds, glm::radians(fov));
        ASSERT_TRUE(isFinite(camera.view()));
        ASSERT_TRUE(isFinite(camera.projection(4.0f / 3.0f)));
        const glm::vec3 centre = project(camera, bounds.center());
        EXPECT_NEAR(centre.x, 0.0f, 1e-3f);
        EXPECT_NEAR(centre.y, 0.0f, 1e-3f);
        EXPECT_GT(centre.z, 0.0f);
        EXPECT_LT(centre.z, 1.0f);
    }
    const LightRig rig(bounds);
    for (const PointLight& light : rig.lightsAt(1.0, LightRig::kMaxLights)) {
        ASSERT_TRUE(std::isfinite(light.position.x) && std::isfinite(light.position.y) &&
                    std::isfinite(light.position.z));
    }
}

TEST(LargeScenes, AnExplicitFarCameraLooksAtItsTarget) {
    FlyCamera camera;
    camera.lookAt({3e7f, 5e7f, 9e7f}, {0.0f, 0.0f, 0.0f});
    camera.nearPlane = 1e6f;
    camera.farPlane = 1e9f;
    const glm::vec3 target = project(camera, {0.0f, 0.0f, 0.0f});
    EXPECT_NEAR(target.x, 0.0f, 1e-3f);
    EXPECT_NEAR(target.y, 0.0f, 1e-3f);
}

INSTANTIATE_TEST_SUITE_P(Sizes, LargeScenes,
                         ::testing::Values(1e-3f, 1.0f, 1e4f, 1e7f, 1e10f, 1e16f));

}  // namespace
}  // namespace shadelab
