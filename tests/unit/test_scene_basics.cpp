#include <gtest/gtest.h>

#include "scene/scene.hpp"

namespace shadelab {
namespace {

TEST(SceneBasics, BoundsCoverAllVertices) {
    Scene scene;
    scene.vertices = {{{-1, 2, 3}, {0, 1, 0}}, {{4, -5, 6}, {0, 1, 0}}};
    computeBounds(scene);
    EXPECT_EQ(scene.bounds.min, glm::vec3(-1, -5, 3));
    EXPECT_EQ(scene.bounds.max, glm::vec3(4, 2, 6));
}

}  // namespace
}  // namespace shadelab
