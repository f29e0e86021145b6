// The A/B split view and loading a scene at runtime (the path the viewer's drop callback and
// Load button take), headless.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/scene_switch.hpp"
#include "app/session.hpp"
#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "shared/gpu_types.h"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 130;  // an odd split point: 0.4 * 130 = 52
constexpr std::uint32_t kHeight = 80;

class SplitView : public GpuTest {};

TEST_F(SplitView, EachHalfEqualsTheSameHalfOfAFullRender) {
    Material material;
    material.name = "test";
    material.diffuse = {0.6f, 0.4f, 0.3f};
    material.specular = {0.5f, 0.5f, 0.5f};
    material.shininess = 64.0f;
    material.metalness = 0.5f;
    const Scene scene = makeSphereAndPlane({}, material, material);
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FlyCamera camera = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    const std::vector<PointLight> lights = {{{2.5f, 4.0f, 3.5f}, {1.0f, 1.0f, 1.0f}}};
    const ShadingConfig left{ShadingModel::BlinnPhong, View::Final, {}};
    const ShadingConfig right{ShadingModel::PbrCustom,
                              View::Final,
                              {Ndf::Beckmann, Masking::SmithGgx, DiffuseTerm::Burley}};
    FrameInput input = makeInput(camera, float(kWidth) / kHeight, lights, left);
    const FrameImages fullLeft = renderer.render(input);
    input.shading = right;
    const FrameImages fullRight = renderer.render(input);
    input.shading = left;
    input.splitRight = right;
    input.splitPosition = 0.4f;
    const FrameImages split = renderer.render(input);

    const std::uint32_t column = 52;
    int differingColumns = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const FrameImages& expected = x < column ? fullLeft : fullRight;
            ASSERT_EQ(linearAt(split, x, y), linearAt(expected, x, y)) << "pixel " << x << "," << y;
        }
    }
    // The two models really differ, so the comparison proves each half has its own.
    for (std::uint32_t x = 0; x < kWidth; ++x) {
        differingColumns +=
            linearAt(fullLeft, x, kHeight / 2) != linearAt(fullRight, x, kHeight / 2);
    }
    EXPECT_GT(differingColumns, 20);
    // The divider is drawn on the display image only, in the two columns left of the split.
    EXPECT_EQ(split.display[(std::size_t(kHeight / 2) * kWidth + column - 1) * 4], 255);
}

class SceneSwitch : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        folder_ = std::filesystem::path(::testing::TempDir()) / "shadelab-switch";
        std::filesystem::create_directories(folder_);
    }
    void TearDown() override {
        std::filesystem::remove_all(folder_);
        GpuTest::TearDown();
    }
    std::string write(const std::string& name, const std::string& text) const {
        const auto path = folder_ / name;
        std::ofstream(path) << text;
        return path.string();
    }
    std::filesystem::path folder_;
};

TEST_F(SceneSwitch, AGoodFileReplacesTheSceneAndABadOneKeepsIt) {
    SceneOptions options;
    options.useCache = false;
    Session session(options);  // the built-in material test
    HeadlessRenderer headless(context(), session.scene(), {64, 48});
    const std::size_t builtinTriangles = session.scene().triangleCount();

    const std::string bad = write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    const auto badResult = switchScene(session, headless.renderer(), bad, false);
    ASSERT_TRUE(badResult.has_value());
    EXPECT_NE(badResult->find("bad.obj:3"), std::string::npos) << *badResult;
    EXPECT_EQ(session.scene().triangleCount(), builtinTriangles);
    EXPECT_FALSE(
        switchScene(session, headless.renderer(), (folder_ / "missing.obj").string(), false)
            ->empty());

    const std::string good =
        write("quad.obj", "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 4 3 2\n");
    EXPECT_FALSE(switchScene(session, headless.renderer(), good, false).has_value());
    EXPECT_EQ(session.scene().name, "quad");
    EXPECT_EQ(session.scene().triangleCount(), 2u);
    // The renderer draws the new scene: the quad fills the middle of the view from above.
    session.camera().lookAt({0.0f, 3.0f, 0.01f}, {0.0f, 0.0f, 0.0f});
    const FrameImages images = headless.render(session.frameInput(64.0f / 48.0f));
    EXPECT_TRUE(covered(images, 32, 24));
    EXPECT_FALSE(covered(images, 0, 0));
}

}  // namespace
}  // namespace shadelab::testing

namespace shadelab::testing {
namespace {

class HalfPrecisionTarget : public GpuTest {};

// The rgba16f target holds the same radiance in half precision: 11 significant bits, so within
// one unit in the last place, 2^-10 relative (Vulkan lets the conversion round either way),
// or 2^-24 absolute near zero.
TEST_F(HalfPrecisionTarget, MatchesTheFullPrecisionTargetToHalfPrecision) {
    Material material;
    material.name = "test";
    material.diffuse = {0.7f, 0.4f, 0.2f};
    material.shininess = 200.0f;
    material.metalness = 0.2f;
    const Scene scene = makeSphereAndPlane({}, material, material);
    const FlyCamera camera = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    const std::vector<PointLight> lights = {{{2.5f, 4.0f, 3.5f}, {3.0f, 3.0f, 3.0f}}};
    const FrameInput input = makeInput(camera, 1.5f, lights, {ShadingModel::Pbr, View::Final, {}},
                                       {0.05f, 0.05f, 0.05f});
    HeadlessRenderer full(context(), scene, {96, 64}, HdrPrecision::Float32);
    HeadlessRenderer half(context(), scene, {96, 64}, HdrPrecision::Float16);
    const FrameImages a = full.render(input);
    const FrameImages b = half.render(input);
    int differing = 0;
    float brightest = 0.0f;
    for (std::size_t i = 0; i < a.linear.size(); ++i) {
        const float tolerance = std::abs(a.linear[i]) * (1.0f / 1024.0f) + 1e-7f;
        ASSERT_NEAR(a.linear[i], b.linear[i], tolerance) << "value " << i;
        differing += a.linear[i] != b.linear[i];
        brightest = std::max(brightest, a.linear[i]);
    }
    EXPECT_GT(differing, 100);   // really rounded, so really a half-precision target
    EXPECT_GT(brightest, 1.0f);  // and unclamped
    EXPECT_EQ(a.display.size(), b.display.size());
}

}  // namespace
}  // namespace shadelab::testing
