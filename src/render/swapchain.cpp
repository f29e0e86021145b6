#include "render/swapchain.hpp"

#include <algorithm>
#include <string>

#include "vk/barriers.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace shadelab {

namespace {

VkSurfaceFormatKHR chooseFormat(const vk::Context& context) {
    std::uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), context.surface(),
                                                  &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), context.surface(),
                                                  &count, formats.data()));
    // An *_SRGB format lets the hardware encode; otherwise output.frag encodes itself.
    for (const VkFormat preferred : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB,
                                     VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}) {
        for (const auto& format : formats) {
            if (format.format == preferred &&
                format.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
                return format;
            }
        }
    }
    if (formats.empty()) {
        throw vk::VulkanError("vkGetPhysicalDeviceSurfaceFormatsKHR", VK_ERROR_FORMAT_NOT_SUPPORTED,
                              __FILE__, __LINE__);
    }
    return formats.front();
}

VkPresentModeKHR choosePresentMode(const vk::Context& context, bool vsync) {
    if (vsync) {
        return VK_PRESENT_MODE_FIFO_KHR;  // always supported
    }
    std::uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physicalDevice(), context.surface(),
                                                       &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physicalDevice(), context.surface(),
                                                       &count, modes.data()));
    for (const VkPresentModeKHR preferred :
         {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
        if (std::find(modes.begin(), modes.end(), preferred) != modes.end()) {
            return preferred;
        }
    }
    return VK_PRESENT_MODE_FIFO_KHR;
}

}  // namespace

Swapchain::Swapchain(const vk::Context& context, std::function<VkExtent2D()> framebufferSize,
                     bool vsync)
    : context_(context), framebufferSize_(std::move(framebufferSize)) {
    const VkSurfaceFormatKHR format = chooseFormat(context);
    format_ = format.format;
    colorSpace_ = format.colorSpace;
    presentMode_ = choosePresentMode(context, vsync);
    recreate();
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(context_.device());
}

bool Swapchain::recreate() {
    VkSurfaceCapabilitiesKHR caps{};
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physicalDevice(),
                                                       context_.surface(), &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {  // the surface size follows the swapchain's
        const VkExtent2D window = framebufferSize_();
        extent.width =
            std::clamp(window.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height =
            std::clamp(window.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    const VkExtent2D window = framebufferSize_();
    if (extent.width == 0 || extent.height == 0 || window.width == 0 || window.height == 0) {
        return false;  // minimized: try again on a later frame
    }

    // Images still in flight belong to the old swapchain; wait before retiring it.
    context_.waitIdle();
    // One more than the minimum, so the app need not wait for the presentation engine to
    // release an image before it can render the next frame.
    std::uint32_t imageCount = caps.minImageCount + 1;
    if (caps.maxImageCount != 0) {
        imageCount = std::min(imageCount, caps.maxImageCount);
    }
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = context_.surface();
    info.minImageCount = imageCount;
    info.imageFormat = format_;
    info.imageColorSpace = colorSpace_;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    // Where the surface allows it, the deferred path copies its display image in instead of
    // running the output pass (Renderer::canFuseOutput).
    copyDestination_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0;
    if (copyDestination_) {
        info.imageUsage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    }
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    if (!(caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)) {
        info.compositeAlpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    }
    info.presentMode = presentMode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_.get();
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &swapchain));
    views_.clear();
    swapchain_ = {context_.device(), swapchain};  // destroys the old one
    context_.setName(swapchain, "swapchain");
    extent_ = extent;

    std::uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain, &count, nullptr));
    images_.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain, &count, images_.data()));
    for (std::uint32_t i = 0; i < count; ++i) {
        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = images_[i];
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = format_;
        viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view = VK_NULL_HANDLE;
        VK_CHECK(vkCreateImageView(context_.device(), &viewInfo, nullptr, &view));
        views_.emplace_back(context_.device(), view);
        context_.setName(view, "swapchain view " + std::to_string(i));
    }
    while (renderFinished_.size() < count) {
        VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore semaphore = VK_NULL_HANDLE;
        VK_CHECK(vkCreateSemaphore(context_.device(), &semaphoreInfo, nullptr, &semaphore));
        context_.setName(semaphore, "render finished " + std::to_string(renderFinished_.size()));
        renderFinished_.emplace_back(context_.device(), semaphore);
    }
    outOfDate_ = false;
    ++recreations_;
    return true;
}

std::optional<Swapchain::Acquired> Swapchain::acquire(VkSemaphore acquired) {
    if (outOfDate_ && !recreate()) {
        return std::nullopt;
    }
    std::uint32_t index = 0;
    const VkResult result = vkAcquireNextImageKHR(
        context_.device(), swapchain_, vk::kGpuWaitTimeoutNs, acquired, VK_NULL_HANDLE, &index);
    if (result == VK_ERROR_OUT_OF_DATE_KHR) {
        // Nothing was acquired and the semaphore stays unsignalled; recreate next frame.
        outOfDate_ = true;
        return std::nullopt;
    }
    if (result == VK_SUBOPTIMAL_KHR) {
        // The image is acquired (and the semaphore will be signalled): draw and present
        // it, then recreate.
        outOfDate_ = true;
    } else {
        VK_CHECK(result);
    }
    Acquired image;
    image.index = index;
    image.target = {images_[index], views_[index],
                    extent_,        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    format_,        copyDestination_};
    image.renderFinished = renderFinished_[index];
    return image;
}

void Swapchain::recordPresentTransition(VkCommandBuffer commands, const Acquired& image) const {
    // Presentation reads the image after the render-finished semaphore; the semaphore
    // carries the memory dependency, so the destination side is empty.
    vk::barrier(
        commands,
        {{image.target.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE}});
}

void Swapchain::present(const Acquired& image) {
    const VkSwapchainKHR swapchain = swapchain_;
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &image.renderFinished;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain;
    info.pImageIndices = &image.index;
    const VkResult result = vkQueuePresentKHR(context_.queue(), &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) {
        outOfDate_ = true;
        return;
    }
    VK_CHECK(result);
}

}  // namespace shadelab
