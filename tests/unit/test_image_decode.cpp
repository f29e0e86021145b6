#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "gltf_writer.hpp"
#include "io/image_decode.hpp"
#include "obj_test_support.hpp"

namespace shadelab {
namespace {

using testing::png16Bytes;
using testing::pngBytes;

TextureImage decoded(const std::vector<std::uint8_t>& bytes) {
    TextureImage image;
    std::string problem;
    EXPECT_TRUE(decodeImage(bytes, image, problem)) << problem;
    return image;
}

std::string problemOf(const std::vector<std::uint8_t>& bytes) {
    TextureImage image;
    std::string problem;
    EXPECT_FALSE(decodeImage(bytes, image, problem));
    EXPECT_TRUE(image.pixels.empty());
    return problem;
}

TEST(ImageDecode, EightBitLayoutsExpandToRgba) {
    const TextureImage grey = decoded(pngBytes(2, 1, 1, {10, 200}));
    EXPECT_EQ(grey.pixels, (std::vector<std::uint8_t>{10, 10, 10, 255, 200, 200, 200, 255}));
    const TextureImage greyAlpha = decoded(pngBytes(1, 1, 2, {7, 99}));
    EXPECT_EQ(greyAlpha.pixels, (std::vector<std::uint8_t>{7, 7, 7, 99}));
    const TextureImage rgb = decoded(pngBytes(1, 2, 3, {1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(rgb.pixels, (std::vector<std::uint8_t>{1, 2, 3, 255, 4, 5, 6, 255}));
    EXPECT_EQ(rgb.width, 1u);
    EXPECT_EQ(rgb.height, 2u);
    const TextureImage rgba = decoded(pngBytes(1, 1, 4, {1, 2, 3, 4}));
    EXPECT_EQ(rgba.pixels, (std::vector<std::uint8_t>{1, 2, 3, 4}));
    EXPECT_FALSE(rgba.sixteenBit);
}

TEST(ImageDecode, SixteenBitKeepsItsPrecision) {
    const TextureImage rgb = decoded(png16Bytes(2, 1, 3, {1, 2, 3, 40000, 50000, 65535}));
    ASSERT_TRUE(rgb.sixteenBit);
    ASSERT_EQ(rgb.pixels.size(), 2u * 4 * 2);
    std::uint16_t values[8];
    std::memcpy(values, rgb.pixels.data(), sizeof(values));
    EXPECT_EQ(values[0], 1);
    EXPECT_EQ(values[2], 3);
    EXPECT_EQ(values[3], 65535);  // opaque
    EXPECT_EQ(values[4], 40000);
    EXPECT_EQ(values[6], 65535);
    const TextureImage greyAlpha = decoded(png16Bytes(1, 1, 2, {300, 400}));
    std::memcpy(values, greyAlpha.pixels.data(), 8);
    EXPECT_EQ(values[0], 300);
    EXPECT_EQ(values[1], 300);
    EXPECT_EQ(values[3], 400);
}

TEST(ImageDecode, BadImagesAreRefusedWithAReason) {
    EXPECT_EQ(problemOf({}), "is empty");
    EXPECT_NE(problemOf({'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'})
                  .find("not a PNG or JPEG"),
              std::string::npos);
    std::vector<std::uint8_t> truncated = pngBytes(32, 32, 4, std::vector<std::uint8_t>(4096, 3));
    truncated.resize(truncated.size() - 20);
    EXPECT_NE(problemOf(truncated).find("truncated or corrupt"), std::string::npos);
    // A chunk claiming more bytes than the file has: refused before stb_image would grow its
    // buffer to the claimed length (about 1.2 GB here; found by the image fuzzer).
    std::vector<std::uint8_t> overlong = pngBytes(2, 2, 4, std::vector<std::uint8_t>(16, 3));
    const std::size_t idat = 8 + 25;  // the chunk after the signature and IHDR
    ASSERT_EQ(std::memcmp(overlong.data() + idat + 4, "IDAT", 4), 0);
    overlong[idat] = 0x47;
    overlong[idat + 1] = 0x0d;
    EXPECT_EQ(problemOf(overlong),
              "is truncated or corrupt: a PNG chunk runs past the end of the file");
    std::vector<std::uint8_t> huge = png16Bytes(1, 1, 4, {1, 2, 3, 4});
    huge[18] = 0x75;  // width 30000
    huge[19] = 0x30;
    huge[22] = 0x75;  // height 30000
    huge[23] = 0x30;
    EXPECT_NE(problemOf(huge).find("declares 30000 x 30000 texels"), std::string::npos);
    // Within each side's limit, over the texel count: 16384 x 8192 is 128 Mi texels.
    huge[18] = 0x40;
    huge[19] = 0x00;
    huge[22] = 0x20;
    huge[23] = 0x00;
    EXPECT_NE(problemOf(huge).find("declares 16384 x 8192 texels"), std::string::npos);
    std::vector<std::uint8_t> zero = png16Bytes(1, 1, 4, {1, 2, 3, 4});
    zero[19] = 0;
    EXPECT_NE(problemOf(zero).find("has no texels"), std::string::npos);
}

TEST(ImageDecode, ReadFileRangeRefusesSpecialFiles) {
    const std::filesystem::path folder = testing_support::makeTempFolder("io");
    std::vector<std::uint8_t> bytes;
    std::string problem;
    EXPECT_FALSE(readFileRange(folder / "missing", 0, 0, bytes, problem));
    EXPECT_EQ(problem, "no such file");
    EXPECT_FALSE(readFileRange(folder, 0, 0, bytes, problem));
    EXPECT_EQ(problem, "is a directory");
    EXPECT_FALSE(readFileRange("/dev/zero", 0, 0, bytes, problem));
    EXPECT_EQ(problem, "is a character device, not a regular file");
    testing::writeBytes(folder / "f", {1, 2, 3, 4, 5});
    ASSERT_TRUE(readFileRange(folder / "f", 1, 3, bytes, problem)) << problem;
    EXPECT_EQ(bytes, (std::vector<std::uint8_t>{2, 3, 4}));
    EXPECT_FALSE(readFileRange(folder / "f", 3, 3, bytes, problem));
    EXPECT_NE(problem.find("truncated"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
