#include "render/ui_overlay_pass.hpp"

#include <algorithm>

#include <imgui.h>
#include <imgui_impl_vulkan.h>

#include "util/errors.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"

namespace shadelab {

namespace {

void checkImguiResult(VkResult result) {
    if (result != VK_SUCCESS) {
        vk::throwVulkanError("ImGui Vulkan backend", result, __FILE__, __LINE__);
    }
}

PFN_vkVoidFunction loadFunction(const char* name, void* instance) {
    // Through the instance: valid for device functions too (dispatched by the loader).
    return vkGetInstanceProcAddr(static_cast<VkInstance>(instance), name);
}

}  // namespace

UiOverlayPass::UiOverlayPass(const vk::Context& context, const Swapchain& swapchain)
    : context_(context) {
    const VkDevice device = context.device();
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
    pool_ = vk::createDescriptorPool(context, 16, sizes, "UI descriptor pool",
                                     // the backend frees sets
                                     VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT);

    // Loads what the output pass wrote and leaves the image ready for the present barrier.
    VkAttachmentDescription attachment{};
    attachment.format = swapchain.format();
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    const VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &reference;
    // The output pass's colour writes must land before the UI blends over them.
    VkSubpassDependency dependency{};
    dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
    dependency.dstSubpass = 0;
    dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependency.dstAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo renderPassInfo{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    renderPassInfo.attachmentCount = 1;
    renderPassInfo.pAttachments = &attachment;
    renderPassInfo.subpassCount = 1;
    renderPassInfo.pSubpasses = &subpass;
    renderPassInfo.dependencyCount = 1;
    renderPassInfo.pDependencies = &dependency;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    VK_CHECK(vkCreateRenderPass(device, &renderPassInfo, nullptr, &renderPass));
    renderPass_ = {device, renderPass};
    context.setName(renderPass, "UI render pass");

    VkInstance instance = context.instance();
    if (!ImGui_ImplVulkan_LoadFunctions(loadFunction, instance)) {
        throw UserError("the ImGui Vulkan backend could not load its Vulkan functions");
    }
    imageCount_ = swapchain.imageCount();
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = instance;
    info.PhysicalDevice = context.physicalDevice();
    info.Device = device;
    info.QueueFamily = context.queueFamily();
    info.Queue = context.queue();
    info.DescriptorPool = pool_;
    info.MinImageCount = std::max(2u, imageCount_);
    info.ImageCount = std::max(2u, imageCount_);
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImguiResult;
    ImGui_ImplVulkan_Init(&info, renderPass_);
    vk::submitAndWait(
        context, [](VkCommandBuffer commands) { ImGui_ImplVulkan_CreateFontsTexture(commands); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

UiOverlayPass::~UiOverlayPass() {
    // The backend's buffers and pipeline may still be used by frames in flight.
    vkDeviceWaitIdle(context_.device());
    ImGui_ImplVulkan_Shutdown();
}

void UiOverlayPass::ensureFramebuffers(const Swapchain& swapchain) {
    if (framebufferGeneration_ == swapchain.recreations()) {
        return;
    }
    // Called after acquire, when a recreated swapchain has already waited for the device.
    framebuffers_.clear();
    for (std::uint32_t i = 0; i < swapchain.imageCount(); ++i) {
        const VkImageView view = swapchain.view(i);
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = renderPass_;
        info.attachmentCount = 1;
        info.pAttachments = &view;
        info.width = swapchain.extent().width;
        info.height = swapchain.extent().height;
        info.layers = 1;
        VkFramebuffer framebuffer = VK_NULL_HANDLE;
        VK_CHECK(vkCreateFramebuffer(context_.device(), &info, nullptr, &framebuffer));
        framebuffers_.emplace_back(context_.device(), framebuffer);
    }
    if (swapchain.imageCount() != imageCount_) {
        imageCount_ = swapchain.imageCount();
        ImGui_ImplVulkan_SetMinImageCount(std::max(2u, imageCount_));
    }
    framebufferGeneration_ = swapchain.recreations();
}

void UiOverlayPass::newFrame() {
    ImGui_ImplVulkan_NewFrame();
}

void UiOverlayPass::record(VkCommandBuffer commands, const Swapchain& swapchain,
                           const Swapchain::Acquired& image, ImDrawData* drawData) {
    ensureFramebuffers(swapchain);
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = renderPass_;
    begin.framebuffer = framebuffers_[image.index];
    begin.renderArea = {{0, 0}, swapchain.extent()};
    vkCmdBeginRenderPass(commands, &begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(drawData, commands);
    vkCmdEndRenderPass(commands);
}

}  // namespace shadelab
