#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shadelab {

// A decoded image, as the file held it, before any colour-space conversion: 4 channels
// (grey, grey+alpha and RGB are expanded: grey -> (g, g, g, 1), grey+alpha -> (g, g, g, a),
// RGB -> (r, g, b, 1)), rows tightly packed, top row first, 8 or 16 bits a channel (16-bit
// values in native byte order).
struct TextureImage {
    std::string source;  // the file, or "model.glb: image 3", for messages
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    bool sixteenBit = false;
    std::vector<std::uint8_t> pixels;  // width * height * 4 * (sixteenBit ? 2 : 1) bytes
};

}  // namespace shadelab
