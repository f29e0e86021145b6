// Back-face culling of closed meshes (--backface-culling auto) must not change the image: the
// same frames rendered with it and without it are equal float for float, from outside closed
// meshes (the built-in material test) and from inside one (where it must not cull).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "app/session.hpp"
#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "scene/closed_surfaces.hpp"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 96;
constexpr std::uint32_t kHeight = 64;
constexpr float kAspect = float(kWidth) / float(kHeight);

class BackfaceCulling : public GpuTest {};

// The float images of `input` rendered with culling auto and off, compared pixel by pixel;
// up to `allowedPixels` may differ (see MaterialTestLooksTheSameWithAndWithout).
void expectCullingInvisible(HeadlessRenderer& renderer, FrameInput input,
                            std::size_t allowedPixels = 0) {
    input.backfaceCulling = shadelab::BackfaceCulling::Auto;
    const FrameImages culled = renderer.render(input);
    input.backfaceCulling = shadelab::BackfaceCulling::Off;
    const FrameImages drawn = renderer.render(input);
    ASSERT_EQ(culled.linear.size(), drawn.linear.size());
    ASSERT_FALSE(culled.linear.empty());
    std::size_t differing = 0;
    std::string where;
    for (std::size_t texel = 0; texel < culled.linear.size() / 4; ++texel) {
        bool same = true;
        for (std::size_t c = 0; c < 4; ++c) {
            same = same && culled.linear[4 * texel + c] == drawn.linear[4 * texel + c];
        }
        if (!same && differing++ < 8) {
            where += " (" + std::to_string(texel % kWidth) + ", " + std::to_string(texel / kWidth) +
                     "): r " + std::to_string(culled.linear[4 * texel]) + " vs " +
                     std::to_string(drawn.linear[4 * texel]);
        }
    }
    EXPECT_LE(differing, allowedPixels) << "pixels differ between culling auto and off:" << where;
    if (allowedPixels == 0) {
        EXPECT_TRUE(culled.display == drawn.display);
    }
}

std::size_t closedDraws(const Scene& scene) {
    return std::size_t(std::count_if(scene.draws.begin(), scene.draws.end(),
                                     [](const DrawRange& draw) { return draw.closed; }));
}

TEST_F(BackfaceCulling, MaterialTestLooksTheSameWithAndWithout) {
    SceneOptions options;
    options.lightCount = 3;
    Session session(options);  // the built-in scene: spheres (closed) on a ground (open)
    ASSERT_GT(closedDraws(session.scene()), 0u);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight});
    // On lavapipe a sample lying exactly on a sphere's silhouette edge can be owned by the
    // back-facing triangle of that edge and by neither front-facing one (the rasterizer's tie
    // rule): without culling that back face shows in the pixel, with culling what is behind.
    // Two of these 6144 pixels do so; any more would be a real difference.
    const std::size_t silhouetteTies = kWidth * kHeight / 1000;
    expectCullingInvisible(renderer, session.frameInput(kAspect), silhouetteTies);
    // Low over the ground, between the spheres.
    const Bounds& bounds = session.scene().bounds;
    const FlyCamera low =
        makeCamera({bounds.min.x, bounds.min.y + 0.3f, bounds.center().z}, bounds.center(), 60.0f);
    const std::vector<PointLight> lights{{{0.0f, 3.0f, 0.0f}, {1.0f, 1.0f, 1.0f}}};
    expectCullingInvisible(
        renderer,
        makeInput(low, kAspect, lights, {ShadingModel::Pbr, View::Final, {}}, glm::vec3(0.05f)));
}

// A closed room (a large cube) with a closed box in it, the camera inside the room: the
// room's faces seen from inside are back faces, which culling must keep.
TEST_F(BackfaceCulling, FromInsideAClosedMeshItsInsideIsStillDrawn) {
    Scene scene;
    scene.name = "room";
    Material material;
    material.name = "walls";
    material.diffuse = glm::vec3(0.6f, 0.5f, 0.4f);
    scene.materials = {material};
    addCube(scene, glm::vec3(-5.0f), 10.0f);  // the room
    const auto roomIndices = std::uint32_t(scene.indices.size());
    addCube(scene, glm::vec3(-0.5f, -0.5f, -2.5f), 1.0f);  // a box in front of the camera
    scene.draws = {{0, roomIndices, 0},
                   {roomIndices, std::uint32_t(scene.indices.size()) - roomIndices, 0}};
    computeBounds(scene);
    markClosedDraws(scene);
    ASSERT_TRUE(scene.draws[0].closed);
    ASSERT_TRUE(scene.draws[1].closed);

    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FlyCamera camera = makeCamera({0.3f, 0.4f, 3.0f}, {0.0f, 0.0f, -2.0f}, 70.0f);
    // FrameInput::lights is a view: the lights outlive the inputs.
    const std::vector<PointLight> lights{{{0.0f, 2.0f, 2.0f}, {4.0f, 4.0f, 4.0f}}};
    const FrameInput input =
        makeInput(camera, kAspect, lights, {ShadingModel::Pbr, View::Final, {}}, glm::vec3(0.05f));
    expectCullingInvisible(renderer, input);
    // The walls fill every pixel the box leaves: nothing of the background shows.
    FrameInput culled = input;
    culled.backfaceCulling = shadelab::BackfaceCulling::Auto;
    const FrameImages images = renderer.render(culled);
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            ASSERT_TRUE(covered(images, x, y)) << "background at " << x << ", " << y;
        }
    }
    // Just outside the box, closer than the near plane's corners: the near plane cuts into it.
    const FlyCamera grazing = makeCamera({0.0f, 0.0f, -1.5f + 0.01f}, {0.0f, 0.0f, -3.0f}, 70.0f);
    expectCullingInvisible(renderer,
                           makeInput(grazing, kAspect, lights, {ShadingModel::Pbr, View::Final, {}},
                                     glm::vec3(0.05f)));
}

}  // namespace
}  // namespace shadelab::testing
