#include "render/offscreen_target.hpp"

#include "vk/context.hpp"

namespace shadelab {

OffscreenTarget::OffscreenTarget(const vk::Context& context, VkExtent2D extent, HdrPrecision)
    : capture_(context) {
    image_ = vk::createImage(context, extent, kFormat,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                 VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT, "offscreen display image");
    capture_.reserve(extent, true);
}

OutputTarget OffscreenTarget::target() const {
    // The image's previous use is the readback copy of an earlier frame.
    return {image_.get(),
            image_.view,
            image_.extent,
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
            kFormat,
            true};
}

void OffscreenTarget::recordReadback(VkCommandBuffer commands, const Renderer& renderer) {
    // The next frame's output pass overwrites the image from UNDEFINED after waiting for
    // the copy (target()), so it can stay in its transfer layout.
    capture_.record(commands, target(), kFormat, &renderer, false);
}

}  // namespace shadelab
