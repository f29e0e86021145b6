#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace shadelab {

// The image formats `render --output` writes, by the file name's extension in any case
// (.png, .PFM); nullopt for any other name.
enum class ImageFileKind { Png, Pfm };
std::optional<ImageFileKind> imageFileKind(const std::filesystem::path& path);

// Writes 8-bit RGBA pixels (top row first) as an RGB PNG. Throws UserError on failure.
void writePng(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
              const std::vector<std::uint8_t>& rgba);

// Encodes 8-bit pixels of `channels` channels (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA; top row
// first) as PNG bytes, for texture files. Throws UserError on failure.
std::vector<std::uint8_t> encodePng(std::uint32_t width, std::uint32_t height, int channels,
                                    const std::vector<std::uint8_t>& pixels);

// Writes float RGBA pixels (top row first) as a little-endian colour PFM ("PF"): linear,
// unclamped 32-bit floats. PFM stores the bottom row first; this takes care of it.
void writePfm(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
              const std::vector<float>& rgba);

struct PfmImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<float> rgb;  // top row first

    const float* pixel(std::uint32_t x, std::uint32_t y) const {
        return &rgb[(std::size_t(y) * width + x) * 3];
    }
};

// Reads a colour PFM of either endianness. Throws UserError on malformed files.
PfmImage readPfm(const std::filesystem::path& path);

}  // namespace shadelab
