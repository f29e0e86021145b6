// Which draws the renderer culls (cullModeFor): only where no back face can be seen.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/cull_modes.hpp"

namespace shadelab {
namespace {

const Bounds kUnitBox{glm::vec3(0.0f), glm::vec3(1.0f)};

Bounds nearRegionAt(const glm::vec3& eye, const glm::vec3& target) {
    const glm::mat4 view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    const glm::mat4 projection = glm::perspective(glm::radians(50.0f), 1.5f, 0.05f, 500.0f);
    return nearRegionBounds(projection * view, eye);
}

VkCullModeFlags modeFor(bool closed, AlphaMode alpha, bool doubleSided, const glm::vec3& eye,
                        BackfaceCulling culling = BackfaceCulling::Auto) {
    DrawRange draw;
    draw.closed = closed;
    return cullModeFor(draw, {alpha, doubleSided}, kUnitBox, nearRegionAt(eye, {0.5f, 0.5f, 0.5f}),
                       culling);
}

TEST(CullModes, ClosedOpaqueDrawSeenFromOutsideIsCulled) {
    EXPECT_EQ(modeFor(true, AlphaMode::Opaque, true, {0.5f, 0.5f, 5.0f}), VK_CULL_MODE_BACK_BIT);
}

TEST(CullModes, NotFromInsideNorWhereTheNearPlaneCutsIn) {
    EXPECT_EQ(modeFor(true, AlphaMode::Opaque, true, {0.5f, 0.5f, 0.5f}), VK_CULL_MODE_NONE);
    // Outside, but closer to the box than the near plane's corners reach.
    EXPECT_EQ(modeFor(true, AlphaMode::Opaque, true, {0.5f, 0.5f, 1.01f}), VK_CULL_MODE_NONE);
}

TEST(CullModes, OpenSeeThroughOrSwitchedOffDrawsBothSides) {
    const glm::vec3 outside(0.5f, 0.5f, 5.0f);
    EXPECT_EQ(modeFor(false, AlphaMode::Opaque, true, outside), VK_CULL_MODE_NONE);
    EXPECT_EQ(modeFor(true, AlphaMode::Mask, true, outside), VK_CULL_MODE_NONE);
    EXPECT_EQ(modeFor(true, AlphaMode::Blend, true, outside), VK_CULL_MODE_NONE);
    EXPECT_EQ(modeFor(true, AlphaMode::Opaque, true, outside, BackfaceCulling::Off),
              VK_CULL_MODE_NONE);
}

TEST(CullModes, SingleSidedMaterialsAreCulledAlways) {
    EXPECT_EQ(modeFor(false, AlphaMode::Blend, false, {0.5f, 0.5f, 0.5f}, BackfaceCulling::Off),
              VK_CULL_MODE_BACK_BIT);
}

}  // namespace
}  // namespace shadelab
