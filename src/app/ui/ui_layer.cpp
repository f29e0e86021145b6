#include "app/ui/ui_layer.hpp"

#include <cmath>

#include <imgui.h>
#include <imgui_impl_glfw.h>

#include "app/window.hpp"
#include "vk/formats.hpp"

namespace shadelab {

namespace {

float srgbToLinear(float value) {
    return value <= 0.04045f ? value / 12.92f : std::pow((value + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

UiLayer::UiLayer(Window& window, const vk::Context& context, const Swapchain& swapchain) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini left in the user's working directory
    ImGui::StyleColorsDark();
    if (vk::isSrgb(swapchain.format())) {
        // ImGui's colours are sRGB-encoded values; an *_SRGB swapchain would encode them
        // again and wash the panel out. Decode them once so they display as designed.
        for (ImVec4& color : ImGui::GetStyle().Colors) {
            color = ImVec4(srgbToLinear(color.x), srgbToLinear(color.y), srgbToLinear(color.z),
                           color.w);
        }
    }
    // Chains to the window's own callbacks, which were installed first.
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
    overlay_ = std::make_unique<UiOverlayPass>(context, swapchain);
}

UiLayer::~UiLayer() {
    if (frameStarted_) {
        ImGui::EndFrame();
    }
    overlay_.reset();  // the Vulkan backend goes before the context it belongs to
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void UiLayer::beginFrame() {
    UiOverlayPass::newFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    frameStarted_ = true;
}

bool UiLayer::wantsKeyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}
bool UiLayer::wantsMouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}

void UiLayer::record(VkCommandBuffer commands, const Swapchain& swapchain,
                     const Swapchain::Acquired& image) {
    ImGui::Render();
    frameStarted_ = false;
    overlay_->record(commands, swapchain, image, ImGui::GetDrawData());
}

}  // namespace shadelab
