// The environment maps on the CPU: the equirectangular mapping, bilinear lookup, the sky.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/environment.hpp"

namespace shadelab {
namespace {

TEST(EnvironmentMap, EquirectangularMappingRoundTrips) {
    for (double u = 0.01; u < 1.0; u += 0.07) {
        for (double v = 0.01; v < 1.0; v += 0.09) {
            const glm::dvec2 back = equirectUv(equirectDirection({u, v}));
            EXPECT_NEAR(back.x, u, 1e-12);
            EXPECT_NEAR(back.y, v, 1e-12);
        }
    }
    // The image centre looks along -Z, the top row is +Y, u grows towards +X.
    const glm::dvec3 centre = equirectDirection({0.5, 0.5});
    EXPECT_NEAR(centre.z, -1.0, 1e-12);
    EXPECT_NEAR(equirectDirection({0.5, 0.0}).y, 1.0, 1e-12);
    EXPECT_NEAR(equirectDirection({0.75, 0.5}).x, 1.0, 1e-12);
}

TEST(EnvironmentMap, RotationTurnsAboutTheVerticalAxis) {
    // A map turned by +90 degrees (counter-clockwise seen from above) shows at world -Z
    // what it had at +X.
    const glm::dvec3 mapped = toMapFrame({0.0, 0.0, -1.0}, 90.0);
    EXPECT_NEAR(mapped.x, 1.0, 1e-12);
    EXPECT_NEAR(mapped.z, 0.0, 1e-12);
    const glm::dvec3 up = toMapFrame({0.0, 1.0, 0.0}, 37.0);
    EXPECT_NEAR(up.y, 1.0, 1e-12);
}

TEST(EnvironmentMap, BilinearLookupInterpolatesAndWraps) {
    EnvironmentMap map;
    map.texels.assign(std::size_t(kEnvironmentWidth) * kEnvironmentHeight, glm::vec4(0.0f));
    const std::uint32_t row = kEnvironmentHeight / 2;
    map.texels[std::size_t(row) * kEnvironmentWidth + 0] = glm::vec4(4.0f);
    // Half-way between the last column's centre and the first's (across the seam).
    const glm::dvec3 d = equirectDirection({0.0, (row + 0.5) / kEnvironmentHeight});
    EXPECT_NEAR(sampleBilinear(map, d).x, 2.0, 1e-6);
    const glm::dvec3 atCentre =
        equirectDirection({0.5 / kEnvironmentWidth, (row + 0.5) / kEnvironmentHeight});
    EXPECT_NEAR(sampleBilinear(map, atCentre).x, 4.0, 1e-6);
}

TEST(EnvironmentMap, SkyHasUnitZenithAndItsSun) {
    const glm::vec3 sun = glm::normalize(glm::vec3(0.35f, 0.6f, -0.72f));
    const EnvironmentMap sky = makeSky(sun);
    ASSERT_EQ(sky.texels.size(), std::size_t(kEnvironmentWidth) * kEnvironmentHeight);
    // Zenith luminance 0.2 (Rec. 709 luminance of the linear sRGB texel near the zenith).
    const glm::dvec3 zenith = sampleBilinear(sky, {0.0, 1.0, 0.0});
    EXPECT_NEAR(0.2126 * zenith.x + 0.7152 * zenith.y + 0.0722 * zenith.z, 0.2, 0.01);
    EXPECT_GT(zenith.z, zenith.x);  // blue
    // Irradiance from the sun's disk on a surface facing it: 4 times its colour, within the
    // disk's texel coverage; the rest of the sky adds about as much again.
    double sunIrradiance = 0.0;
    double total = 0.0;
    for (std::uint32_t j = 0; j < kEnvironmentHeight; ++j) {
        const double theta0 = std::numbers::pi * j / kEnvironmentHeight;
        const double theta1 = std::numbers::pi * (j + 1) / kEnvironmentHeight;
        const double solidAngle =
            2.0 * std::numbers::pi / kEnvironmentWidth * (std::cos(theta0) - std::cos(theta1));
        for (std::uint32_t i = 0; i < kEnvironmentWidth; ++i) {
            const glm::dvec3 d =
                equirectDirection({(i + 0.5) / kEnvironmentWidth, (j + 0.5) / kEnvironmentHeight});
            const double cosine = glm::dot(d, glm::dvec3(sun));
            if (cosine <= 0.0) {
                continue;
            }
            const double value = sky.texels[std::size_t(j) * kEnvironmentWidth + i].r;
            total += value * cosine * solidAngle;
            if (cosine > std::cos(3.0 * std::numbers::pi / 180.0)) {
                sunIrradiance += value * cosine * solidAngle;
            }
        }
    }
    EXPECT_NEAR(sunIrradiance, 4.0, 0.3);
    EXPECT_GT(total - sunIrradiance, 0.2);
    EXPECT_LT(total - sunIrradiance, 4.0);
    for (const glm::vec4& texel : sky.texels) {
        ASSERT_TRUE(std::isfinite(texel.r) && texel.r >= 0.0f);
    }
}

}  // namespace
}  // namespace shadelab
