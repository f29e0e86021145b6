// Multisample anti-aliasing of the scene pass: the resolve averages the samples, so pixels
// a surface covers completely keep exactly their 1x value and edge pixels blend the two sides.
// Every render here runs under the validation layer with synchronization validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "render/msaa.hpp"
#include "shared/gpu_types.h"
#include "test_scenes.hpp"
#include "util/errors.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 96;
constexpr std::uint32_t kHeight = 64;
constexpr float kAspect = float(kWidth) / float(kHeight);

bool supports(const vk::Context& context, std::uint32_t samples) {
    const auto counts =
        supportedSampleCounts(context, HdrPrecision::Float32, Renderer::kDepthFormat);
    return std::find(counts.begin(), counts.end(), samples) != counts.end();
}

// A square, rotated so that no edge follows the pixel grid, of one emissive colour and no
// other reflectance: flat-shaded, its radiance is exactly `color` wherever it is drawn.
Scene makeFlatSquare(const glm::vec3& color) {
    Scene scene;
    scene.name = "flat-square";
    Material material;
    material.name = "emitter";
    material.diffuse = glm::vec3(0.0f);
    material.specular = glm::vec3(0.0f);
    material.emissive = color;
    scene.materials = {material};
    const float angle = 0.35f;
    const glm::vec2 u(std::cos(angle), std::sin(angle));
    const glm::vec2 v(-u.y, u.x);
    for (const glm::vec2 corner :
         {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        const glm::vec2 p = corner.x * u + corner.y * v;
        scene.vertices.push_back({{p.x, p.y, 0.0f}, {0.0f, 0.0f, 1.0f}});
    }
    scene.indices = {0, 1, 2, 0, 2, 3};
    scene.draws.push_back({0, 6, 0});
    computeBounds(scene);
    return scene;
}

class Msaa : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        if (!supports(context(), 4)) {
            GTEST_SKIP() << "the device has no 4x MSAA for the HDR target";
        }
    }
};

// Renders the flat square at 1x and 4x into HDR targets of `precision` and checks the
// resolve: interior pixels keep their 1x value exactly, edge pixels are the coverage-weighted
// mix of the two sides' values (up to `tolerance`, absolute, per channel).
void expectInteriorKeptAndEdgesBlended(const vk::Context& context, HdrPrecision precision,
                                       float tolerance) {
    const glm::vec3 squareColor(0.9f, 0.5f, 0.2f);
    const glm::vec3 background(0.05f, 0.1f, 0.6f);
    const Scene scene = makeFlatSquare(squareColor);
    HeadlessRenderer single(context, scene, {kWidth, kHeight}, precision, embeddedShaderCode(), 1);
    HeadlessRenderer multi(context, scene, {kWidth, kHeight}, precision, embeddedShaderCode(), 4);
    const FlyCamera camera = makeCamera({0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f});
    FrameInput input = makeInput(camera, kAspect, {}, {ShadingModel::BlinnPhong, View::Final, {}});
    input.background = background;
    const FrameImages one = single.render(input);
    const FrameImages four = multi.render(input);
    // The two sides as the target stores them (rounded to half precision with rgba16f): the
    // 1x render's centre pixel is inside the square, its corner pixel outside.
    const glm::vec3 square = glm::vec3(linearAt(one, kWidth / 2, kHeight / 2));
    const glm::vec3 clear = glm::vec3(linearAt(one, 0, 0));
    ASSERT_TRUE(covered(one, kWidth / 2, kHeight / 2));
    ASSERT_FALSE(covered(one, 0, 0));
    ASSERT_NEAR(square.r, squareColor.r, 1e-3f);
    ASSERT_NEAR(clear.b, background.b, 1e-3f);

    // A pixel is interior when it and its 8 neighbours are on the same side at 1x.
    const auto interior = [&](std::uint32_t x, std::uint32_t y) {
        if (x == 0 || y == 0 || x + 1 == kWidth || y + 1 == kHeight) {
            return false;
        }
        const bool side = covered(one, x, y);
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if (covered(one, x + dx, y + dy) != side) {
                    return false;
                }
            }
        }
        return true;
    };
    int interiorPixels = 0, blendedPixels = 0, singleBlended = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const glm::vec4 a = linearAt(one, x, y);
            const glm::vec4 b = linearAt(four, x, y);
            // Without MSAA a pixel is one side or the other, never in between.
            singleBlended += a.a != 0.0f && a.a != 1.0f;
            if (interior(x, y)) {
                ++interiorPixels;
                ASSERT_EQ(a, b) << "interior pixel " << x << "," << y;
                continue;
            }
            // Alpha is the resolved coverage (geometry writes 1, the clear 0), so an edge
            // pixel must be the coverage-weighted mix of the two sides, which lies between
            // them channel by channel.
            const float coverage = b.a;
            blendedPixels += coverage > 0.0f && coverage < 1.0f;
            for (int c = 0; c < 3; ++c) {
                const float low = std::min(square[c], clear[c]);
                const float high = std::max(square[c], clear[c]);
                ASSERT_GE(b[c], low - tolerance) << "pixel " << x << "," << y;
                ASSERT_LE(b[c], high + tolerance) << "pixel " << x << "," << y;
                ASSERT_NEAR(b[c], clear[c] + coverage * (square[c] - clear[c]), tolerance)
                    << "pixel " << x << "," << y;
            }
        }
    }
    EXPECT_GT(interiorPixels, int(kWidth * kHeight) / 2);
    EXPECT_EQ(singleBlended, 0);
    // The square's outline crosses some 150 pixel columns and rows: most of its pixels blend.
    EXPECT_GT(blendedPixels, 100);
}

TEST_F(Msaa, InteriorPixelsEqualTheSingleSampleRenderAndEdgesBlendBothSides) {
    expectInteriorKeptAndEdgesBlended(context(), HdrPrecision::Float32, 1e-5f);
}

TEST_F(Msaa, TheHalfPrecisionTargetResolvesAsTheFullOneDoes) {
    const auto counts =
        supportedSampleCounts(context(), HdrPrecision::Float16, Renderer::kDepthFormat);
    if (std::find(counts.begin(), counts.end(), 4u) == counts.end()) {
        GTEST_SKIP() << "the device has no 4x MSAA for the rgba16f target";
    }
    // The resolve averages four half-precision samples; its result is rounded to half
    // precision too: within one unit in the last place (2^-11 relative, below 1 here).
    expectInteriorKeptAndEdgesBlended(context(), HdrPrecision::Float16, 1e-3f);
}

// Debug views, the split view and light markers render with MSAA (validation clean), and
// pixels away from silhouettes keep their 1x values up to the small difference between two
// triangles' interpolants at a shared pixel's centre.
TEST_F(Msaa, DebugViewsSplitViewAndMarkersMatchTheSingleSampleRenderInside) {
    Material material;
    material.name = "test";
    material.diffuse = {0.6f, 0.4f, 0.3f};
    material.specular = {0.5f, 0.5f, 0.5f};
    material.shininess = 64.0f;
    material.metalness = 0.5f;
    const Scene scene = makeSphereAndPlane({}, material, material);
    HeadlessRenderer single(context(), scene, {kWidth, kHeight});
    HeadlessRenderer multi(context(), scene, {kWidth, kHeight}, HdrPrecision::Float32,
                           embeddedShaderCode(), 4);
    const FlyCamera camera = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    const std::vector<PointLight> lights = {{{2.5f, 4.0f, 3.5f}, {1.0f, 1.0f, 1.0f}},
                                            {{-1.5f, 2.0f, 1.0f}, {0.2f, 0.9f, 0.3f}}};

    struct Case {
        const char* name;
        ShadingConfig shading;
        std::optional<ShadingConfig> splitRight;
        bool markers;
    };
    const ShadingConfig pbrCustom{ShadingModel::PbrCustom,
                                  View::Final,
                                  {Ndf::Beckmann, Masking::SmithGgx, DiffuseTerm::Burley}};
    const Case cases[] = {
        {"final", {ShadingModel::Pbr, View::Final, {}}, std::nullopt, false},
        {"normal view", {ShadingModel::Pbr, View::Normal, {}}, std::nullopt, false},
        {"position view", {ShadingModel::BlinnPhong, View::Position, {}}, std::nullopt, false},
        {"D view", {ShadingModel::Pbr, View::D, {}}, std::nullopt, false},
        {"split", {ShadingModel::BlinnPhong, View::Final, {}}, pbrCustom, false},
        {"markers", {ShadingModel::Pbr, View::Final, {}}, std::nullopt, true},
    };
    // Which surface each pixel shows at 1x (0: none, 1: sphere, 2: plane), from the position
    // view: silhouettes are where it changes, and there MSAA rightly blends.
    const SphereAndPlane shape;
    const FrameImages positions = single.render(
        makeInput(camera, kAspect, lights, {ShadingModel::BlinnPhong, View::Position, {}}));
    const auto surfaceAt = [&](std::uint32_t x, std::uint32_t y) {
        if (!covered(positions, x, y)) {
            return 0;
        }
        const glm::vec3 p(linearAt(positions, x, y));
        return glm::length(p - shape.center) < shape.radius + 1e-3f ? 1 : 2;
    };
    for (const Case& test : cases) {
        SCOPED_TRACE(test.name);
        FrameInput input = makeInput(camera, kAspect, lights, test.shading, glm::vec3(0.02f));
        input.splitRight = test.splitRight;
        input.splitPosition = 0.4f;
        const FrameImages withoutMarkers = single.render(input);
        input.lightMarkers = test.markers;
        const FrameImages one = single.render(input);
        const FrameImages four = multi.render(input);
        const std::uint32_t splitColumn = 38;  // 0.4 * 96, rounded
        int compared = 0, edges = 0, markerPixels = 0;
        double worst = 0.0;
        for (std::uint32_t y = 0; y < kHeight; ++y) {
            for (std::uint32_t x = 0; x < kWidth; ++x) {
                edges += linearAt(four, x, y).a > 0.0f && linearAt(four, x, y).a < 1.0f;
                markerPixels += linearAt(one, x, y) != linearAt(withoutMarkers, x, y);
            }
        }
        for (std::uint32_t y = 1; y + 1 < kHeight; ++y) {
            for (std::uint32_t x = 1; x + 1 < kWidth; ++x) {
                // Inside one surface: the 9 pixels around show it at 1x, no light marker
                // is near, and the split's dividing column is not among them.
                bool inside = surfaceAt(x, y) != 0 &&
                              !(test.splitRight && x + 1 >= splitColumn && x <= splitColumn);
                for (int dy = -1; dy <= 1 && inside; ++dy) {
                    for (int dx = -1; dx <= 1 && inside; ++dx) {
                        inside = surfaceAt(x + dx, y + dy) == surfaceAt(x, y) &&
                                 linearAt(one, x + dx, y + dy) ==
                                     linearAt(withoutMarkers, x + dx, y + dy);
                    }
                }
                if (!inside) {
                    continue;
                }
                ++compared;
                const glm::vec3 centre(linearAt(one, x, y));
                const glm::vec3 delta = glm::vec3(linearAt(four, x, y)) - centre;
                worst = std::max(worst, double(glm::length(delta) / (1.0f + glm::length(centre))));
            }
        }
        EXPECT_GT(compared, int(kWidth * kHeight) / 4);
        EXPECT_GT(edges, 20);  // the sphere's and plane's outlines against the background
        // Where two triangles share a pixel, each shades at the pixel centre, one of them
        // extrapolated: the two differ by the tessellation (the sphere's facets lie up to
        // r (1 - cos(pi / 48)) = 2.1e-3 inside it), amplified by shading (highlights).
        // Measured on lavapipe: 2.1e-3 (position view) to 5.7e-3 (the split's Blinn-Phong).
        EXPECT_LT(worst, 1e-2);
        if (test.markers) {
            EXPECT_GT(markerPixels, 0);
        }
    }
}

TEST_F(Msaa, SampleCountChangesAtRunTimeGiveTheSameImagesAsFreshRenderers) {
    const Scene scene = makeFlatSquare({0.3f, 0.8f, 0.4f});
    const FlyCamera camera = makeCamera({0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f});
    FrameInput input = makeInput(camera, kAspect, {}, {ShadingModel::BlinnPhong, View::Final, {}});
    input.background = {0.5f, 0.1f, 0.1f};
    HeadlessRenderer fresh1(context(), scene, {kWidth, kHeight});
    HeadlessRenderer fresh4(context(), scene, {kWidth, kHeight}, HdrPrecision::Float32,
                            embeddedShaderCode(), 4);
    const FrameImages expected1 = fresh1.render(input);
    const FrameImages expected4 = fresh4.render(input);
    ASSERT_NE(expected1.linear, expected4.linear);

    HeadlessRenderer switching(context(), scene, {kWidth, kHeight});
    for (const std::uint32_t samples : {4u, 1u, 4u}) {
        switching.renderer().setSampleCount(samples);
        EXPECT_EQ(switching.renderer().sampleCount(), samples);
        // Several frames, so both frame slots run with the new targets.
        const FrameImages images = switching.render([&](int) { return input; }, 3);
        EXPECT_EQ(images.linear, samples == 4 ? expected4.linear : expected1.linear);
        EXPECT_EQ(images.display, samples == 4 ? expected4.display : expected1.display);
    }
}

class MsaaSupport : public GpuTest {};

TEST_F(MsaaSupport, UnsupportedCountsAreRefusedWithAUserError) {
    const auto counts =
        supportedSampleCounts(context(), HdrPrecision::Float32, Renderer::kDepthFormat);
    ASSERT_FALSE(counts.empty());
    EXPECT_EQ(counts.front(), 1u);
    const Scene scene = makeFlatSquare({1.0f, 1.0f, 1.0f});
    HeadlessRenderer renderer(context(), scene, {16, 16});
    int refused = 0;
    for (const std::uint32_t samples : kMsaaChoices) {
        if (std::find(counts.begin(), counts.end(), samples) != counts.end()) {
            continue;
        }
        ++refused;
        EXPECT_THROW(HeadlessRenderer(context(), scene, {16, 16}, HdrPrecision::Float32,
                                      embeddedShaderCode(), samples),
                     UserError);
        EXPECT_THROW(renderer.renderer().setSampleCount(samples), UserError);
        EXPECT_EQ(renderer.renderer().sampleCount(), 1u);
    }
    if (refused == 0) {
        GTEST_SKIP() << "the device supports every offered count";
    }
    // The renderer still works after the refusals.
    const FlyCamera camera = makeCamera({0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f});
    renderer.render(makeInput(camera, 1.0f, {}, {ShadingModel::BlinnPhong, View::Final, {}}));
}

}  // namespace
}  // namespace shadelab::testing
