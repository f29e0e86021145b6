#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace shadelab {

// Linear RGB radiance, rows top to bottom, three floats per texel.
struct FloatImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<float> rgb;
};

// Limits checked against the file's declared size before any texel is allocated: a
// corrupt or hostile header cannot make the decoder ask for gigabytes.
inline constexpr std::uint32_t kMaxEnvironmentWidth = 16384;
inline constexpr std::uint32_t kMaxEnvironmentHeight = 8192;
inline constexpr std::uint64_t kMaxEnvironmentFileBytes = std::uint64_t(1) << 30;

// Reads an equirectangular environment map: Radiance RGBE (.hdr, via stb_image) or OpenEXR
// (.exr, via tinyexr), chosen by the file's extension. Only regular files are read (a FIFO
// or device would block or never end). Throws UserError, one line naming the file and the
// problem, for anything else: missing, empty, truncated, malformed, too large, or holding
// negative or non-finite texels.
FloatImage readEnvironmentFile(const std::filesystem::path& path);

enum class EnvironmentFileFormat { Hdr, Exr };

// The decoding half of readEnvironmentFile, for bytes already in memory (the fuzzer's input):
// the same checks and messages, `label` standing for the file's name.
FloatImage decodeEnvironmentFile(std::span<const unsigned char> bytes, EnvironmentFileFormat format,
                                 const std::string& label);

}  // namespace shadelab
