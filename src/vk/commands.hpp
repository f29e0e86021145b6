#pragma once

#include <volk.h>

#include <functional>

namespace shadelab::vk {

class Context;

// Records commands with `record`, submits them and waits (bounded) for completion. For
// one-off work outside the frame loop: uploads, readbacks in tests.
void submitAndWait(const Context& context, const std::function<void(VkCommandBuffer)>& record);

}  // namespace shadelab::vk
