#include "app/supersample.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "util/errors.hpp"

namespace shadelab {

VkExtent2D supersampledExtent(ImageSize size, std::uint32_t factor, std::uint32_t maxDimension) {
    const std::uint64_t width = std::uint64_t(size.width) * factor;
    const std::uint64_t height = std::uint64_t(size.height) * factor;
    if (width > maxDimension || height > maxDimension) {
        throw UserError("--supersample " + std::to_string(factor) + ": the supersampled image " +
                        std::to_string(width) + "x" + std::to_string(height) +
                        " exceeds the device's largest image dimension, " +
                        std::to_string(maxDimension));
    }
    return {std::uint32_t(width), std::uint32_t(height)};
}

std::vector<float> boxFilter(const std::vector<float>& rgba, std::uint32_t width,
                             std::uint32_t height, std::uint32_t factor) {
    if (factor < 1) {
        throw std::invalid_argument("boxFilter: the factor must be at least 1");
    }
    const std::size_t wideWidth = std::size_t(width) * factor;
    if (rgba.size() != wideWidth * height * factor * 4) {
        throw std::invalid_argument("boxFilter: the image does not have factor^2 times the pixels");
    }
    if (factor == 1) {
        return rgba;
    }
    std::vector<float> out(std::size_t(width) * height * 4);
    const double weight = 1.0 / double(factor * factor);
    for (std::uint32_t y = 0; y < height; ++y) {
        for (std::uint32_t x = 0; x < width; ++x) {
            double sum[4] = {0.0, 0.0, 0.0, 0.0};
            for (std::uint32_t dy = 0; dy < factor; ++dy) {
                const float* row =
                    &rgba[((std::size_t(y) * factor + dy) * wideWidth + std::size_t(x) * factor) *
                          4];
                for (std::uint32_t i = 0; i < factor * 4; ++i) {
                    sum[i % 4] += double(row[i]);
                }
            }
            float* pixel = &out[(std::size_t(y) * width + x) * 4];
            for (int c = 0; c < 4; ++c) {
                pixel[c] = float(sum[c] * weight);
            }
        }
    }
    return out;
}

std::vector<std::uint8_t> encodeDisplay(const std::vector<float>& rgba, std::uint32_t width,
                                        std::uint32_t height, const DisplaySettings& display,
                                        int dividerColumn) {
    if (rgba.size() != std::size_t(width) * height * 4) {
        throw std::invalid_argument("encodeDisplay: the image does not have width x height pixels");
    }
    std::vector<std::uint8_t> out(rgba.size());
    for (std::uint32_t y = 0; y < height; ++y) {
        for (std::uint32_t x = 0; x < width; ++x) {
            const std::size_t i = (std::size_t(y) * width + x) * 4;
            const bool divider =
                dividerColumn >= 0 && (int(x) == dividerColumn || int(x) == dividerColumn - 1);
            const glm::vec3 shown =
                divider ? glm::vec3(1.0f)
                        : displayLinear({rgba[i], rgba[i + 1], rgba[i + 2]}, display);
            for (int c = 0; c < 3; ++c) {
                // As a UNORM_SRGB attachment stores it: encoded, then rounded to nearest.
                out[i + c] = std::uint8_t(std::lround(encodeSrgb(shown[c]) * 255.0f));
            }
            out[i + 3] = 255;
        }
    }
    return out;
}

}  // namespace shadelab
