#include "scene/bump_maps.hpp"

#include <cmath>
#include <cstring>
#include <vector>

namespace shadelab {

namespace {

// Texel (x, y) channel c in [0, 1].
float channel(const TextureImage& image, std::size_t texel, int c) {
    if (image.sixteenBit) {
        std::uint16_t value;
        std::memcpy(&value, image.pixels.data() + (texel * 4 + std::size_t(c)) * 2, 2);
        return float(value) / 65535.0f;
    }
    return float(image.pixels[texel * 4 + std::size_t(c)]) / 255.0f;
}

}  // namespace

bool looksLikeNormalMap(const TextureImage& image) {
    const std::size_t texels = std::size_t(image.width) * image.height;
    if (texels == 0) {
        return false;
    }
    bool grey = true;
    std::size_t unitLike = 0;
    for (std::size_t t = 0; t < texels; ++t) {
        const float r = channel(image, t, 0);
        const float g = channel(image, t, 1);
        const float b = channel(image, t, 2);
        if (std::abs(r - g) > 2.0f / 255.0f || std::abs(g - b) > 2.0f / 255.0f) {
            grey = false;
        }
        const glm::vec3 n(2.0f * r - 1.0f, 2.0f * g - 1.0f, 2.0f * b - 1.0f);
        const float length = glm::length(n);
        if (length >= 0.8f && length <= 1.2f && n.z > 0.0f) {
            ++unitLike;
        }
    }
    return !grey && unitLike * 10 >= texels * 9;
}

void heightToNormalMap(TextureImage& image, float scale) {
    const std::size_t width = image.width;
    const std::size_t height = image.height;
    std::vector<float> h(width * height);
    for (std::size_t t = 0; t < h.size(); ++t) {
        h[t] = (channel(image, t, 0) + channel(image, t, 1) + channel(image, t, 2)) / 3.0f;
    }
    std::vector<std::uint8_t> pixels(width * height * 4);
    for (std::size_t y = 0; y < height; ++y) {
        const std::size_t up = (y + height - 1) % height;
        const std::size_t down = (y + 1) % height;
        for (std::size_t x = 0; x < width; ++x) {
            const std::size_t left = (x + width - 1) % width;
            const std::size_t right = (x + 1) % width;
            const float dx = 0.5f * (h[y * width + right] - h[y * width + left]);
            const float dy = 0.5f * (h[up * width + x] - h[down * width + x]);  // up the image
            const glm::vec3 n = glm::normalize(glm::vec3(-scale * dx, -scale * dy, 1.0f));
            std::uint8_t* out = &pixels[(y * width + x) * 4];
            for (int c = 0; c < 3; ++c) {
                out[c] = std::uint8_t(std::lround((n[c] * 0.5f + 0.5f) * 255.0f));
            }
            out[3] = 255;
        }
    }
    image.sixteenBit = false;
    image.pixels = std::move(pixels);
}

}  // namespace shadelab
