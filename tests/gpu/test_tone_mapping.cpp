// Exposure and tone mapping in the output pass, checked against the CPU implementation
// (src/shading/tone_mapping.cpp) on an emissive ramp of known radiance: the PNG (display)
// image must be the CPU operator applied to the PFM (linear) image of the same frame, within
// 1/255 after sRGB encoding, for every operator at two exposures; the PFM stays the scene
// radiance before exposure. On the deferred path (SHADELAB_TEST_PATH=deferred) the compute
// pass writes the display image itself (the output pass fused into it), and is held to the
// same operator.
#include <gtest/gtest.h>

#include <cmath>

#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "shading/tone_mapping.hpp"
#include "shared/gpu_types.h"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kStrips = 64;
constexpr std::uint32_t kWidth = kStrips * 3;
constexpr std::uint32_t kHeight = 24;

// Strip i's radiance: 2^(-7 + 11 i / (kStrips - 1)), from 1/128 to 16, times a tint that
// changes every strip, so the per-channel and the hue-dependent operators (PBR Neutral's
// minimum and peak) see unequal channels above and below their thresholds.
glm::vec3 stripRadiance(std::uint32_t strip) {
    static const glm::vec3 tints[] = {
        {1.0f, 1.0f, 1.0f}, {1.0f, 0.55f, 0.2f}, {0.15f, 0.6f, 1.0f}, {1.0f, 0.03f, 0.05f}};
    const float level = std::exp2(-7.0f + 11.0f * float(strip) / float(kStrips - 1));
    return level * tints[strip % 4];
}

// Vertical strips filling the image, each of one emissive colour and no other reflectance,
// given directly in clip space (the test draws them with an identity view-projection).
Scene makeEmissiveRamp() {
    Scene scene;
    scene.name = "emissive-ramp";
    for (std::uint32_t i = 0; i < kStrips; ++i) {
        Material material;
        material.name = "strip " + std::to_string(i);
        material.diffuse = glm::vec3(0.0f);
        material.specular = glm::vec3(0.0f);
        material.emissive = stripRadiance(i);
        scene.materials.push_back(material);
        const float x0 = -1.0f + 2.0f * float(i) / kStrips;
        const float x1 = -1.0f + 2.0f * float(i + 1) / kStrips;
        const auto first = std::uint32_t(scene.vertices.size());
        for (const glm::vec2 p :
             {glm::vec2(x0, -1), glm::vec2(x1, -1), glm::vec2(x1, 1), glm::vec2(x0, 1)}) {
            scene.vertices.push_back({{p.x, p.y, 0.5f}, {0.0f, 0.0f, -1.0f}});
        }
        const auto start = std::uint32_t(scene.indices.size());
        scene.indices.insert(scene.indices.end(),
                             {first, first + 1, first + 2, first, first + 2, first + 3});
        scene.draws.push_back({start, 6, i});
    }
    computeBounds(scene);
    return scene;
}

class ToneMapping : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        renderer_ =
            std::make_unique<HeadlessRenderer>(context(), scene_, VkExtent2D{kWidth, kHeight});
    }
    void TearDown() override {
        renderer_.reset();
        GpuTest::TearDown();
    }

    FrameImages render(const DisplaySettings& display) {
        FrameInput input;
        input.viewProjection = glm::mat4(1.0f);  // the strips are in clip space
        input.shading = {ShadingModel::BlinnPhong, View::Final, {}};
        input.display = display;
        input.path = testRenderPath();
        input.deferredShading = testDeferredShading();
        FrameImages images = renderer_->render(input);
        // Nothing is drawn over the strips: a deferred frame writes its own display image.
        // (The fragment-stage shading never fuses: the output pass follows its draw.)
        EXPECT_EQ(renderer_->renderer().lastOutputFused(),
                  input.path == RenderPath::Deferred &&
                      renderer_->renderer().lastDeferredShading() == DeferredShading::Compute);
        return images;
    }

    Scene scene_ = makeEmissiveRamp();
    std::unique_ptr<HeadlessRenderer> renderer_;
};

// The largest difference, in 8-bit levels, between the GPU's display image and the CPU
// operator `settings` applied to the GPU's linear image.
double worstLevels(const FrameImages& images, const DisplaySettings& settings) {
    double worst = 0.0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const glm::vec3 expected = displayLinear(glm::vec3(linearAt(images, x, y)), settings);
            const std::uint8_t* shown = &images.display[(std::size_t(y) * kWidth + x) * 4];
            for (int c = 0; c < 3; ++c) {
                const double level = 255.0 * double(encodeSrgb(expected[c]));
                worst = std::max(worst, std::abs(double(shown[c]) - level));
            }
        }
    }
    return worst;
}

TEST_F(ToneMapping, TheRampIsTheKnownRadiance) {
    const FrameImages images = render({});
    for (std::uint32_t x = 0; x < kWidth; ++x) {
        const glm::vec3 expected = stripRadiance(x / 3);
        for (std::uint32_t y = 0; y < kHeight; ++y) {
            const glm::vec4 linear = linearAt(images, x, y);
            ASSERT_EQ(glm::vec3(linear), expected) << "pixel " << x << "," << y;
            ASSERT_EQ(linear.a, 1.0f);
        }
    }
}

TEST_F(ToneMapping, DisplayImageIsTheCpuOperatorOfTheLinearImage) {
    const FrameImages reference = render({});
    for (const NamedValue& entry : toneMapperNames()) {
        for (const float exposure : {-1.5f, 2.0f}) {
            const DisplaySettings settings{exposure, ToneMapper(entry.value)};
            SCOPED_TRACE(describeDisplay(settings));
            const FrameImages images = render(settings);
            // The PFM is the scene radiance, before exposure and tone mapping.
            ASSERT_EQ(images.linear, reference.linear);
            EXPECT_LE(worstLevels(images, settings), 1.0);
            // The comparison can tell operators and exposures apart: the same image
            // judged as plain clamp at 0 EV is far off (every ramp value is below 16, so
            // at +2 EV clamp saturates where the others do not).
            EXPECT_GT(worstLevels(images, {}), 8.0);
        }
    }
}

TEST_F(ToneMapping, ClampAtZeroEvIsTheSpecificationsDisplayTransform) {
    const FrameImages images = render({});
    EXPECT_LE(worstLevels(images, {}), 1.0);
    // Exactly clamp and sRGB: strips at or above 1 show 255 in every channel above 1.
    const std::uint32_t lastStrip = kStrips - 1;
    const std::uint8_t* brightest = &images.display[(lastStrip * 3 + 1) * 4];
    EXPECT_EQ(brightest[0], 255);  // 16 * 1.0
}

}  // namespace
}  // namespace shadelab::testing
