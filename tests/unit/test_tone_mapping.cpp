// The CPU tone mappers (src/shading/tone_mapping.cpp), which the GPU tests use as the
// reference of the output pass, against values worked out by hand from the published
// equations.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shading/tone_mapping.hpp"

namespace shadelab {
namespace {

glm::vec3 show(glm::vec3 radiance, ToneMapper toneMapper, float exposure = 0.0f) {
    return displayLinear(radiance, {exposure, toneMapper});
}

TEST(ToneMapping, ClampIsTheSpecificationsTransform) {
    EXPECT_EQ(show({2.0f, 0.5f, -1.0f}, ToneMapper::Clamp), glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_EQ(show({0.25f, 0.125f, 0.0f}, ToneMapper::Clamp, 1.0f), glm::vec3(0.5f, 0.25f, 0.0f));
    EXPECT_EQ(show({0.25f, 0.125f, 0.0f}, ToneMapper::Clamp, -2.0f),
              glm::vec3(0.0625f, 0.03125f, 0.0f));
}

TEST(ToneMapping, ReinhardHalvesOneAndApproachesOne) {
    EXPECT_FLOAT_EQ(show(glm::vec3(1.0f), ToneMapper::Reinhard).x, 0.5f);
    EXPECT_FLOAT_EQ(show(glm::vec3(0.5f), ToneMapper::Reinhard, 1.0f).x, 0.5f);
    EXPECT_FLOAT_EQ(show(glm::vec3(3.0f), ToneMapper::Reinhard).x, 0.75f);
    EXPECT_LT(show(glm::vec3(1e4f), ToneMapper::Reinhard).x, 1.0f);
}

TEST(ToneMapping, AcesIsNarkowiczsFit) {
    // (x (2.51 x + 0.03)) / (x (2.43 x + 0.59) + 0.14)
    EXPECT_EQ(show(glm::vec3(0.0f), ToneMapper::Aces), glm::vec3(0.0f));
    EXPECT_NEAR(show(glm::vec3(1.0f), ToneMapper::Aces).x, 2.54 / 3.16, 1e-6);
    EXPECT_NEAR(show(glm::vec3(0.18f), ToneMapper::Aces).x,
                0.18 * (2.51 * 0.18 + 0.03) / (0.18 * (2.43 * 0.18 + 0.59) + 0.14), 1e-6);
    // The fit exceeds 1 (towards 2.51 / 2.43) for bright input; the display clamps it.
    EXPECT_EQ(show(glm::vec3(100.0f), ToneMapper::Aces), glm::vec3(1.0f));
}

TEST(ToneMapping, PbrNeutralFollowsTheKhronosEquations) {
    // Above the toe and below the compression start: only the 0.04 offset.
    EXPECT_NEAR(show(glm::vec3(0.5f), ToneMapper::PbrNeutral).x, 0.46, 1e-6);
    // In the toe (x < 0.08): offset x - 6.25 x^2.
    EXPECT_NEAR(show(glm::vec3(0.05f), ToneMapper::PbrNeutral).x, 6.25 * 0.05 * 0.05, 1e-7);
    // A bright grey: peak 99.96 compressed to 1 - 0.24^2 / (99.96 + 0.24 - 0.76).
    const double peak = 100.0 - 0.04;
    const double newPeak = 1.0 - 0.24 * 0.24 / (peak + 0.24 - 0.76);
    const glm::vec3 grey = show(glm::vec3(100.0f), ToneMapper::PbrNeutral);
    EXPECT_NEAR(grey.x, newPeak, 1e-6);
    EXPECT_EQ(grey.x, grey.y);
    // A bright colour: the peak channel gets newPeak, the others are pulled towards it by
    // g = 1 - 1 / (0.15 (peak - newPeak) + 1).
    const glm::vec3 color = show({4.0f, 2.0f, 1.0f}, ToneMapper::PbrNeutral);
    const double p = 4.0 - 0.04;
    const double n = 1.0 - 0.24 * 0.24 / (p + 0.24 - 0.76);
    const double g = 1.0 - 1.0 / (0.15 * (p - n) + 1.0);
    EXPECT_NEAR(color.r, n, 1e-6);
    EXPECT_NEAR(color.g, (1.96 * n / p) * (1.0 - g) + n * g, 1e-6);
    EXPECT_NEAR(color.b, (0.96 * n / p) * (1.0 - g) + n * g, 1e-6);
}

TEST(ToneMapping, NonFiniteAndNegativeRadianceStayDisplayable) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (const NamedValue& entry : toneMapperNames()) {
        const glm::vec3 shown = show({nan, inf, -inf}, ToneMapper(entry.value), 3.0f);
        SCOPED_TRACE(std::string(entry.name));
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(std::isfinite(shown[c]));
            EXPECT_GE(shown[c], 0.0f);
            EXPECT_LE(shown[c], 1.0f);
        }
        EXPECT_EQ(show(glm::vec3(nan), ToneMapper(entry.value)),
                  show(glm::vec3(0.0f), ToneMapper(entry.value)));
    }
}

TEST(ToneMapping, SrgbEncodingAndNames) {
    EXPECT_EQ(encodeSrgb(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(encodeSrgb(1.0f), 1.0f);
    EXPECT_NEAR(encodeSrgb(0.0031308f), 0.04045f, 1e-5f);
    EXPECT_NEAR(encodeSrgb(0.5f), 0.735357f, 1e-5f);
    EXPECT_EQ(describeDisplay({}), "clamp");
    EXPECT_EQ(describeDisplay({1.5f, ToneMapper::Aces}), "aces, +1.50 EV");
    EXPECT_EQ(toneMapperNames().size(), 4u);
}

}  // namespace
}  // namespace shadelab
