#include "app/screenshot.hpp"

#include <chrono>
#include <cstring>
#include <ctime>

#include "io/image_files.hpp"
#include "render/offscreen_target.hpp"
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

std::string timestampedName() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const auto millis =
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
        1000;
    std::tm local{};
#if defined(_WIN32)
    localtime_s(&local, &seconds);  // the C runtime's thread-safe form, arguments swapped
#else
    localtime_r(&seconds, &local);
#endif
    char name[64];
    std::strftime(name, sizeof(name), "shadelab-%Y%m%d-%H%M%S", &local);
    return std::string(name) + "-" + std::to_string(1000 + millis).substr(1);
}

}  // namespace

void ScreenshotCapture::record(VkCommandBuffer commands, VkImage image, VkFormat format,
                               VkExtent2D extent, const Renderer* linear) {
    if (!isBgra(format) && !isRgba(format)) {
        throw UserError("screenshots need an 8-bit RGBA or BGRA swapchain");
    }
    format_ = format;
    extent_ = extent;
    withLinear_ = linear != nullptr;
    if (linear != nullptr) {
        precision_ = linear->hdrPrecision();
    }
    const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    if (display_.size != pixels * 4) {
        display_ = vk::createBuffer(context_, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                    vk::MemoryUse::HostReadback, "screenshot");
    }
    vk::barrier(
        commands,
        {// The output pass (and the UI, for a full-window shot) wrote it.
         {image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT}});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(commands, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, display_.get(), 1,
                           &region);
    vk::barrier(commands,
                {// Back for whatever draws next into the image; the copy must read it first.
                 {image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT}},
                {{display_.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT}});
    if (linear != nullptr) {
        if (linear_.size != pixels * 16) {
            linear_ = vk::createBuffer(context_, pixels * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       vk::MemoryUse::HostReadback, "screenshot HDR");
        }
        linear->recordHdrReadback(commands, linear_.get());
        vk::barrier(commands, {},
                    {{linear_.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT}});
    }
}

std::vector<std::string> ScreenshotCapture::write(const std::filesystem::path& directory) {
    vk::invalidate(context_, display_);
    const std::size_t pixels = std::size_t(extent_.width) * extent_.height;
    std::vector<std::uint8_t> rgba(pixels * 4);
    std::memcpy(rgba.data(), display_.mapped, rgba.size());
    if (isBgra(format_)) {
        for (std::size_t i = 0; i < pixels; ++i) {
            std::swap(rgba[i * 4], rgba[i * 4 + 2]);
        }
    }
    const std::string name = timestampedName();
    std::vector<std::string> paths;
    const std::filesystem::path png = directory / (name + ".png");
    writePng(png, extent_.width, extent_.height, rgba);
    paths.push_back(png.string());
    if (withLinear_) {
        vk::invalidate(context_, linear_);
        std::vector<float> values(pixels * 4);
        copyLinear(linear_.mapped, precision_, values);
        const std::filesystem::path pfm = directory / (name + ".pfm");
        writePfm(pfm, extent_.width, extent_.height, values);
        paths.push_back(pfm.string());
    }
    return paths;
}

}  // namespace shadelab
