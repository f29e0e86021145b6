#include "render/offscreen_target.hpp"

#include <cstring>

#include <glm/gtc/packing.hpp>

#include "vk/barriers.hpp"
#include "vk/context.hpp"

namespace shadelab {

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

OffscreenTarget::OffscreenTarget(const vk::Context& context, VkExtent2D extent,
                                 HdrPrecision precision)
    : context_(context), precision_(precision) {
    image_ = vk::createImage(context, extent, kFormat,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT, "offscreen display image");
    const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    displayReadback_ = vk::createBuffer(context, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                        vk::MemoryUse::HostReadback, "display readback");
    linearReadback_ = vk::createBuffer(context, pixels * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       vk::MemoryUse::HostReadback, "HDR readback");
}

OutputTarget OffscreenTarget::target() const {
    // The image's previous use is the readback copy of an earlier frame.
    return {image_.get(), image_.view, image_.extent,
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT};
}

void OffscreenTarget::recordReadback(VkCommandBuffer commands, const Renderer& renderer) const {
    vk::barrier(
        commands,
        {// The output pass's writes must be visible to the copy.
         {image_.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
          VK_ACCESS_2_TRANSFER_READ_BIT}});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image_.extent.width, image_.extent.height, 1};
    vkCmdCopyImageToBuffer(commands, image_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           displayReadback_.get(), 1, &region);
    renderer.recordHdrReadback(commands, linearReadback_.get());
    // Make the copied bytes visible to the host once the frame's fence has signalled.
    vk::barrier(
        commands, {},
        {{displayReadback_.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT},
         {linearReadback_.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT}});
}

FrameImages OffscreenTarget::read() const {
    vk::invalidate(context_, displayReadback_);
    vk::invalidate(context_, linearReadback_);
    FrameImages images;
    images.width = image_.extent.width;
    images.height = image_.extent.height;
    const std::size_t pixels = std::size_t(images.width) * images.height;
    images.display.resize(pixels * 4);
    images.linear.resize(pixels * 4);
    std::memcpy(images.display.data(), displayReadback_.mapped, images.display.size());
    copyLinear(linearReadback_.mapped, precision_, images.linear);
    return images;
}

}  // namespace shadelab
