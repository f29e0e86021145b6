#pragma once

#include <volk.h>

#include <functional>

namespace shadelab::vk {

class Context;

// Records commands with `record`, submits them and waits (bounded) for completion. For
// one-off work outside the frame loop: uploads, readbacks in tests.
void submitAndWait(const Context& context, const std::function<void(VkCommandBuffer)>& record);

// A colour attachment of dynamic rendering, in COLOR_ATTACHMENT_OPTIMAL, cleared to zero when
// `load` is CLEAR (set clearValue for another colour).
VkRenderingAttachmentInfo colorAttachment(VkImageView view, VkAttachmentLoadOp load,
                                          VkAttachmentStoreOp store);

}  // namespace shadelab::vk
