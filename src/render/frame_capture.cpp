#include "render/frame_capture.hpp"

#include <cstring>
#include <utility>

#include <glm/gtc/packing.hpp>

#include "util/errors.hpp"
#include "vk/barriers.hpp"
#include "vk/context.hpp"

namespace shadelab {

namespace {

bool isBgra(VkFormat format) {
    return format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
}

bool isRgba(VkFormat format) {
    return format == VK_FORMAT_R8G8B8A8_SRGB || format == VK_FORMAT_R8G8B8A8_UNORM;
}

// Host buffers hold the widest texels of their image: 4 bytes for display, 16 (RGBA32F) for HDR.
constexpr VkDeviceSize kDisplayTexelBytes = 4;
constexpr VkDeviceSize kLinearTexelBytes = 16;

}  // namespace

void copyLinear(const void* texels, HdrPrecision precision, std::vector<float>& out) {
    if (precision == HdrPrecision::Float32) {
        std::memcpy(out.data(), texels, out.size() * sizeof(float));
        return;
    }
    const auto* halves = static_cast<const std::uint16_t*>(texels);
    for (std::size_t i = 0; i < out.size(); i += 2) {
        std::uint32_t pair;
        std::memcpy(&pair, halves + i, sizeof(pair));
        const glm::vec2 values = glm::unpackHalf2x16(pair);
        out[i] = values.x;
        out[i + 1] = values.y;
    }
}

void recordReadback(VkCommandBuffer commands, const ReadbackSource& source, VkBuffer buffer) {
    vk::barrier(
        commands,
        {// The image's last use (the pass that wrote it, or sampled it) must be over
         // before the copy reads it in its transfer layout.
         {source.image, source.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, source.lastStages,
          source.lastWrites, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT}});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {source.extent.width, source.extent.height, 1};
    vkCmdCopyImageToBuffer(commands, source.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1,
                           &region);
    if (source.restoreForDrawing) {
        vk::barrier(
            commands,
            {// Back for whatever draws next into the image; the copy must read it first.
             {source.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
              VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT}});
    }
    // Make the copied bytes visible to the host once the frame's fence has signalled.
    vk::barrier(commands, {},
                {{buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT}});
}

void FrameCapture::reserve(VkExtent2D extent, bool linear) {
    const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    if (display_.size != pixels * kDisplayTexelBytes) {
        display_ = vk::createBuffer(context_, pixels * kDisplayTexelBytes,
                                    VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostReadback,
                                    "display readback");
    }
    if (linear && linear_.size != pixels * kLinearTexelBytes) {
        linear_ =
            vk::createBuffer(context_, pixels * kLinearTexelBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             vk::MemoryUse::HostReadback, "HDR readback");
    }
}

void FrameCapture::record(VkCommandBuffer commands, const OutputTarget& target, VkFormat format,
                          const Renderer* linear, bool restoreForDrawing) {
    if (!isBgra(format) && !isRgba(format)) {
        throw UserError("screenshots need an 8-bit RGBA or BGRA swapchain");
    }
    reserve(target.extent, linear != nullptr);
    format_ = format;
    extent_ = target.extent;
    withLinear_ = linear != nullptr;
    // The output pass (and the UI, for a full-window shot) wrote the target.
    recordReadback(commands,
                   {target.image, target.extent, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, restoreForDrawing},
                   display_.get());
    if (linear != nullptr) {
        precision_ = linear->hdrPrecision();
        recordReadback(commands, linear->hdrReadbackSource(), linear_.get());
    }
}

FrameImages FrameCapture::read() const {
    FrameImages images;
    images.width = extent_.width;
    images.height = extent_.height;
    const std::size_t pixels = std::size_t(images.width) * images.height;
    vk::invalidate(context_, display_);
    images.display.resize(pixels * 4);
    std::memcpy(images.display.data(), display_.mapped, images.display.size());
    if (isBgra(format_)) {
        for (std::size_t i = 0; i < pixels; ++i) {
            std::swap(images.display[i * 4], images.display[i * 4 + 2]);
        }
    }
    if (withLinear_) {
        vk::invalidate(context_, linear_);
        images.linear.resize(pixels * 4);
        copyLinear(linear_.mapped, precision_, images.linear);
    }
    return images;
}

}  // namespace shadelab
