#pragma once

#include <cstdint>
#include <vector>

#include <volk.h>

#include "app/commands.hpp"
#include "shading/tone_mapping.hpp"

namespace shadelab {

// `render --supersample N` (RenderCommand::supersample): the frame is rendered at N times the
// width and height, and each N x N block of its linear HDR image is averaged into one pixel,
// before anything is encoded.

// The image to render for `size` supersampled `factor` times on a device whose images may be
// at most `maxDimension` pixels wide and high; a UserError naming --supersample beyond that.
VkExtent2D supersampledExtent(ImageSize size, std::uint32_t factor, std::uint32_t maxDimension);

// The box filter: `rgba` holds (width * factor) x (height * factor) RGBA float pixels, top row
// first; returns width x height RGBA pixels, each the mean of its factor x factor block (all
// four channels), summed in double so that the order of the additions does not matter.
std::vector<float> boxFilter(const std::vector<float>& rgba, std::uint32_t width,
                             std::uint32_t height, std::uint32_t factor);

// What the output pass does to a linear HDR image, on the CPU (shading/tone_mapping.hpp):
// exposure, tone mapping, clamp, sRGB encoding rounded to 8 bits, and alpha 255; with
// `dividerColumn` >= 0 the split view's divider, the columns dividerColumn - 1 and
// dividerColumn, is white. Returns RGBA8, top row first.
std::vector<std::uint8_t> encodeDisplay(const std::vector<float>& rgba, std::uint32_t width,
                                        std::uint32_t height, const DisplaySettings& display,
                                        int dividerColumn);

}  // namespace shadelab
