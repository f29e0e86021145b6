#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "io/texture_image.hpp"

namespace shadelab {

// What a texture image may cost, checked before anything is allocated for it.
struct ImageLimits {
    // Each side at most this many texels (the largest image Vulkan guarantees is 4096; desktop
    // GPUs take 16384).
    static constexpr std::uint32_t kMaxSide = 16384;
    // At most 64 Mi texels: 256 MiB decoded at 8 bits, 512 MiB at 16 bits a channel.
    static constexpr std::uint64_t kMaxTexels = std::uint64_t(1) << 26;
    // Encoded files (PNG, JPEG) larger than this are not read.
    static constexpr std::uint64_t kMaxFileBytes = std::uint64_t(256) << 20;
};

// Decodes a PNG or JPEG (8 or 16 bits; grey, grey+alpha, RGB or RGBA) into TextureImage's
// layout: 4 channels, top row first. The declared size is checked against ImageLimits from the
// header (stbi_info) before decoding. Returns false with `problem` set (a phrase such as
// "is truncated or corrupt") when the bytes are not a usable image; never throws for bad data.
bool decodeImage(std::span<const std::uint8_t> encoded, TextureImage& image, std::string& problem);

// Reads `length` bytes at `offset` of `path` (length 0: the whole file) into `out`. Only regular
// files are opened: a FIFO, device or directory is refused after a stat that cannot block.
// Returns false with `problem` set to openInputFile's reason ("no such file", "is a named
// pipe (FIFO), not a regular file", ...).
bool readFileRange(const std::filesystem::path& path, std::uint64_t offset, std::uint64_t length,
                   std::vector<std::uint8_t>& out, std::string& problem);

}  // namespace shadelab
