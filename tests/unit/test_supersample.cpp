// The CPU side of `render --supersample`: the box filter that averages each N x N block of the
// supersampled linear image, the size check against the device's limit, and the display
// encoding of the averaged image (the output pass on the CPU).
#include <gtest/gtest.h>

#include <cmath>

#include "app/supersample.hpp"
#include "util/errors.hpp"

namespace shadelab {
namespace {

// An image whose every value tells where it is: channel c of pixel (x, y) is
// x + 100 y + 10000 c, so any sample taken from the wrong place shows.
std::vector<float> coordinateImage(std::uint32_t width, std::uint32_t height) {
    std::vector<float> image(std::size_t(width) * height * 4);
    for (std::uint32_t y = 0; y < height; ++y) {
        for (std::uint32_t x = 0; x < width; ++x) {
            for (std::uint32_t c = 0; c < 4; ++c) {
                image[(std::size_t(y) * width + x) * 4 + c] = float(x + 100 * y + 10000 * c);
            }
        }
    }
    return image;
}

TEST(BoxFilter, AveragesEachBlockInEveryChannel) {
    for (const std::uint32_t factor : {2u, 3u, 4u}) {
        SCOPED_TRACE(factor);
        const std::uint32_t width = 5, height = 3;
        const std::vector<float> wide = coordinateImage(width * factor, height * factor);
        const std::vector<float> out = boxFilter(wide, width, height, factor);
        ASSERT_EQ(out.size(), std::size_t(width) * height * 4);
        for (std::uint32_t y = 0; y < height; ++y) {
            for (std::uint32_t x = 0; x < width; ++x) {
                // The mean of x' over a block is its centre, (x + 0.5) factor - 0.5; so for y'.
                const double cx = (x + 0.5) * factor - 0.5;
                const double cy = (y + 0.5) * factor - 0.5;
                for (std::uint32_t c = 0; c < 4; ++c) {
                    EXPECT_NEAR(out[(std::size_t(y) * width + x) * 4 + c],
                                cx + 100.0 * cy + 10000.0 * c, 1e-3)
                        << x << "," << y << " channel " << c;
                }
            }
        }
    }
}

TEST(BoxFilter, KeepsAConstantImageAndCopiesAtFactorOne) {
    const std::vector<float> flat(8 * 6 * 4, 0.3f);
    for (const float value : boxFilter(flat, 4, 3, 2)) {
        EXPECT_FLOAT_EQ(value, 0.3f);
    }
    const std::vector<float> image = coordinateImage(7, 2);
    EXPECT_EQ(boxFilter(image, 7, 2, 1), image);
}

TEST(BoxFilter, AveragesRadianceNotItsDisplay) {
    // One bright sample among four dark ones: the mean radiance, 4.0, is what the filter
    // keeps (clamping each sample first would give 1.0).
    std::vector<float> wide(2 * 2 * 4, 0.0f);
    wide[0] = 16.0f;
    EXPECT_FLOAT_EQ(boxFilter(wide, 1, 1, 2)[0], 4.0f);
}

TEST(BoxFilter, RefusesImagesOfTheWrongSize) {
    const std::vector<float> image(4 * 4 * 4, 1.0f);
    EXPECT_THROW(boxFilter(image, 2, 2, 3), std::invalid_argument);
    EXPECT_THROW(boxFilter(image, 2, 2, 0), std::invalid_argument);
    EXPECT_NO_THROW(boxFilter(image, 2, 2, 2));
}

TEST(SupersampledExtent, MultipliesWithinTheDevicesLimit) {
    const VkExtent2D extent = supersampledExtent({1280, 720}, 4, 16384);
    EXPECT_EQ(extent.width, 5120u);
    EXPECT_EQ(extent.height, 2880u);
    EXPECT_EQ(supersampledExtent({4096, 10}, 2, 8192).width, 8192u);  // the limit itself fits
    try {
        supersampledExtent({4097, 10}, 2, 8192);
        FAIL() << "expected a UserError";
    } catch (const UserError& error) {
        EXPECT_STREQ(error.what(),
                     "--supersample 2: the supersampled image 8194x20 exceeds the device's "
                     "largest image dimension, 8192");
    }
    EXPECT_THROW(supersampledExtent({10, 3000}, 3, 8192), UserError);
}

TEST(EncodeDisplay, IsTheOutputPassOnTheCpu) {
    const std::vector<float> image = {0.0f,  0.5f,  1.0f,  1.0f,  // black, mid, white
                                      2.0f,  -1.0f, NAN,   1.0f,  // clamped, negative, NaN
                                      0.18f, 0.18f, 0.18f, 0.0f};
    const std::vector<std::uint8_t> out = encodeDisplay(image, 3, 1, {}, -1);
    const std::vector<std::uint8_t> expected = {0,   188, 255, 255,   // sRGB(0.5) = 0.7354
                                                255, 0,   0,   255,   //
                                                118, 118, 118, 255};  // sRGB(0.18) = 0.4614
    EXPECT_EQ(out, expected);
    // Exposure and tone mapping as displayLinear() applies them.
    const std::vector<std::uint8_t> brighter =
        encodeDisplay(image, 3, 1, {1.0f, ToneMapper::Reinhard}, -1);
    EXPECT_EQ(brighter[1], std::uint8_t(std::lround(encodeSrgb(0.5f) * 255.0f)));  // 1 / (1 + 1)
}

TEST(EncodeDisplay, DrawsTheSplitDividerOverTwoColumns) {
    const std::vector<float> black(4 * 2 * 4, 0.0f);
    const std::vector<std::uint8_t> out = encodeDisplay(black, 4, 2, {}, 2);
    for (std::uint32_t y = 0; y < 2; ++y) {
        for (std::uint32_t x = 0; x < 4; ++x) {
            const std::uint8_t value = (x == 1 || x == 2) ? 255 : 0;
            EXPECT_EQ(out[(y * 4 + x) * 4], value) << x << "," << y;
        }
    }
}

}  // namespace
}  // namespace shadelab
