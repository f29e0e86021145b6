#include "render/gpu_textures.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <utility>

#include "shared/gpu_types.h"
#include "util/errors.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"

namespace shadelab {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// Upper bound of the array, whatever the device allows: enough for large scenes (Sponza
// has about 70 textures), and few enough that writing every element at scene load is cheap.
constexpr std::uint32_t kMaxTextureCapacity = 1024;
// The environment's combined image samplers in the same stage and set (map, irradiance, one
// prefiltered map per NDF, directional-albedo tables: src/render/scene_descriptors.cpp).
// With the deferred path's G-buffer images (set 1), which its fragment-stage shading samples
// in the same stage: they count against the same per-stage limits.
constexpr std::uint32_t kOtherSamplers = 3 + SL_NDF_COUNT + 3;
// Scene-pass resources besides the textures that count against maxPerStageResources: the
// frame and light buffers, the materials' buffer and the draw's material, the deferred
// shading's material array, the samplers above and the colour attachment, with room to spare.
constexpr std::uint32_t kOtherStageResources = 9 + kOtherSamplers;

// `limit` less the samplers above, at least 1.
std::uint32_t lessOtherSamplers(std::uint32_t limit) {
    return limit > kOtherSamplers ? limit - kOtherSamplers : 1;
}

double srgbToLinear(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

std::size_t bytesPerTexel(VkFormat format) {
    return format == VK_FORMAT_R16G16B16A16_UNORM ? 8 : 4;
}

// One level of an image as 16-bit or 8-bit channels, tightly packed.
struct Level {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> bytes;
};

// The next level down by a 2x2 box filter (edge texels repeat for odd sizes). Colour
// channels of sRGB images are averaged in linear space, as the GPU's blit does.
Level halve(const Level& source, VkFormat format) {
    Level out{std::max(1u, source.width / 2), std::max(1u, source.height / 2), {}};
    const bool sixteen = format == VK_FORMAT_R16G16B16A16_UNORM;
    const bool srgb = format == VK_FORMAT_R8G8B8A8_SRGB;
    const double maxValue = sixteen ? 65535.0 : 255.0;
    out.bytes.resize(std::size_t(out.width) * out.height * bytesPerTexel(format));
    const auto read = [&](std::uint32_t x, std::uint32_t y, int c) {
        const std::size_t i = (std::size_t(y) * source.width + x) * 4 + std::size_t(c);
        if (sixteen) {
            std::uint16_t v;
            std::memcpy(&v, source.bytes.data() + i * 2, 2);
            return double(v) / maxValue;
        }
        return double(source.bytes[i]) / maxValue;
    };
    for (std::uint32_t y = 0; y < out.height; ++y) {
        for (std::uint32_t x = 0; x < out.width; ++x) {
            for (int c = 0; c < 4; ++c) {
                const bool decode = srgb && c < 3;
                double sum = 0.0;
                for (std::uint32_t dy = 0; dy < 2; ++dy) {
                    for (std::uint32_t dx = 0; dx < 2; ++dx) {
                        const double v = read(std::min(2 * x + dx, source.width - 1),
                                              std::min(2 * y + dy, source.height - 1), c);
                        sum += decode ? srgbToLinear(v) : v;
                    }
                }
                double value = sum / 4.0;
                value = decode ? linearToSrgb(value) : value;
                const double stored = std::round(std::clamp(value, 0.0, 1.0) * maxValue);
                const std::size_t i = (std::size_t(y) * out.width + x) * 4 + std::size_t(c);
                if (sixteen) {
                    const auto v = std::uint16_t(stored);
                    std::memcpy(out.bytes.data() + i * 2, &v, 2);
                } else {
                    out.bytes[i] = std::uint8_t(stored);
                }
            }
        }
    }
    return out;
}

// 16-bit images used as colour: their sRGB encoding is decoded here, since the GPU has no
// 16-bit sRGB format (16-bit linear keeps more than 8-bit sRGB's precision everywhere).
Level decodedSixteenBitColour(const TextureImage& image) {
    Level level{image.width, image.height, image.pixels};
    const std::size_t values = std::size_t(image.width) * image.height * 4;
    for (std::size_t i = 0; i < values; ++i) {
        if (i % 4 == 3) {
            continue;  // alpha is linear
        }
        std::uint16_t v;
        std::memcpy(&v, level.bytes.data() + i * 2, 2);
        v = std::uint16_t(std::lround(srgbToLinear(v / 65535.0) * 65535.0));
        std::memcpy(level.bytes.data() + i * 2, &v, 2);
    }
    return level;
}

VkFilter toVk(TextureFilter filter) {
    return filter == TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

VkSamplerAddressMode toVk(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat:
            return VK_SAMPLER_ADDRESS_MODE_REPEAT;
        case TextureWrap::MirroredRepeat:
            return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        case TextureWrap::ClampToEdge:
            return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

vk::Unique<VkSampler> createSampler(const vk::Context& context, const SamplerSettings& settings,
                                    const std::string& name) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = toVk(settings.magFilter);
    info.minFilter = toVk(settings.minFilter);
    info.mipmapMode = settings.mipFilter == TextureFilter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                                                                   : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = toVk(settings.wrapU);
    info.addressModeV = toVk(settings.wrapV);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.minLod = 0.0f;
    info.maxLod = settings.mipmaps ? VK_LOD_CLAMP_NONE : 0.0f;
    // Anisotropy only for fully linear, mipmapped sampling: it is what it improves, and it
    // leaves NEAREST sampling exactly the texel lookup the reference tests expect.
    const bool linear = settings.magFilter == TextureFilter::Linear &&
                        settings.minFilter == TextureFilter::Linear &&
                        settings.mipFilter == TextureFilter::Linear && settings.mipmaps;
    // Not on CPU implementations: with lavapipe's anisotropic filter a 512x512 render of one
    // textured quad took 70 s instead of 5 (README, "Textures").
    if (linear && context.info().samplerAnisotropy &&
        context.info().type != VK_PHYSICAL_DEVICE_TYPE_CPU) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = std::min(16.0f, context.info().limits.maxSamplerAnisotropy);
    }
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
    context.setName(sampler, name);
    return {context.device(), sampler};
}

bool formatHas(const vk::Context& context, VkFormat format, VkFormatFeatureFlags needed) {
    VkFormatProperties properties{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &properties);
    return (properties.optimalTilingFeatures & needed) == needed;
}

// What one image needs from the upload.
struct PendingImage {
    const TextureImage* source = nullptr;
    VkFormat format = VK_FORMAT_UNDEFINED;
    bool gpuMips = false;               // blit the chain on the GPU; else all levels are staged
    std::vector<Level> levels;          // staged levels (level 0 only when gpuMips)
    std::vector<VkDeviceSize> offsets;  // of each staged level in the staging buffer
};

void imageBarrier(VkCommandBuffer commands, VkImage image, std::uint32_t firstLevel,
                  std::uint32_t levelCount, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = oldLayout;
    b.newLayout = newLayout;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, firstLevel, levelCount, 0, 1};
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(commands, &dependency);
}

// Records the copies of the staged levels (level 0 only, or every level); leaves every level
// in TRANSFER_DST_OPTIMAL.
void recordImageCopies(VkCommandBuffer commands, VkBuffer staging, const PendingImage& pending,
                       const vk::Image& image) {
    const VkImage handle = image.get();
    // Nothing was in the image before: no prior access to wait for.
    imageBarrier(commands, handle, 0, image.mipLevels, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    for (std::size_t l = 0; l < pending.levels.size(); ++l) {
        VkBufferImageCopy region{};
        region.bufferOffset = pending.offsets[l];
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, std::uint32_t(l), 0, 1};
        region.imageExtent = {pending.levels[l].width, pending.levels[l].height, 1};
        vkCmdCopyBufferToImage(commands, staging, handle, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                               &region);
    }
}

// Records the blits of the rest of the chain after recordImageCopies (submitted earlier on
// the same queue: a barrier's first scope covers it); leaves every level in
// SHADER_READ_ONLY_OPTIMAL, visible to fragment-shader sampling.
void recordMipChain(VkCommandBuffer commands, const PendingImage& pending, const vk::Image& image) {
    const VkImage handle = image.get();
    const std::uint32_t levels = image.mipLevels;
    if (pending.gpuMips) {
        std::int32_t width = std::int32_t(image.extent.width);
        std::int32_t height = std::int32_t(image.extent.height);
        for (std::uint32_t l = 1; l < levels; ++l) {
            // Level l - 1 was written (copy or blit); the blit reads it.
            imageBarrier(commands, handle, l - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT);
            const std::int32_t nextWidth = std::max(1, width / 2);
            const std::int32_t nextHeight = std::max(1, height / 2);
            VkImageBlit blit{};
            blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l - 1, 0, 1};
            blit.srcOffsets[1] = {width, height, 1};
            blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
            blit.dstOffsets[1] = {nextWidth, nextHeight, 1};
            vkCmdBlitImage(commands, handle, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, handle,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
            width = nextWidth;
            height = nextHeight;
        }
        if (levels > 1) {
            // Every level but the last was a blit source; the blits must finish before
            // sampling.
            imageBarrier(commands, handle, 0, levels - 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        }
        // The last level was written by the last blit (or by the copy for a 1-level chain).
        imageBarrier(commands, handle, levels - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    } else {
        // All levels were copied; sampling waits for the copies.
        imageBarrier(commands, handle, 0, levels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }
}

}  // namespace

TextureCapacity textureCapacity(const vk::Context& context) {
    const VkPhysicalDeviceLimits& limits = context.info().limits;
    TextureCapacity capacity;
    capacity.dynamicIndexing = context.info().sampledImageArrayDynamicIndexing;
    const std::uint32_t resources = limits.maxPerStageResources > kOtherStageResources
                                        ? limits.maxPerStageResources - kOtherStageResources
                                        : 1;
    if (!capacity.dynamicIndexing) {
        // Each material's set holds its SL_SLOT_COUNT textures, however many the scene has;
        // with the environment's samplers and set 0's one array element that is 16 per stage,
        // which every device allows.
        capacity.textures = 1;
        capacity.sceneTextures = kMaxTextureCapacity;
        return capacity;
    }
    // Combined image samplers count against both the sampler and the sampled-image limits,
    // which the environment's samplers share.
    capacity.textures = std::max(
        1u,
        std::min({kMaxTextureCapacity, lessOtherSamplers(limits.maxPerStageDescriptorSampledImages),
                  lessOtherSamplers(limits.maxPerStageDescriptorSamplers),
                  lessOtherSamplers(limits.maxDescriptorSetSampledImages),
                  lessOtherSamplers(limits.maxDescriptorSetSamplers), resources}));
    capacity.sceneTextures = capacity.textures;
    return capacity;
}

VkFormat textureFormat(const TextureImage& image, bool srgb) {
    if (image.sixteenBit) {
        return VK_FORMAT_R16G16B16A16_UNORM;
    }
    return srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}

std::uint32_t mipLevelCount(std::uint32_t width, std::uint32_t height) {
    return std::uint32_t(std::bit_width(std::max({width, height, 1u})));
}

GpuTextures uploadTextures(const vk::Context& context, const Scene& scene,
                           const TextureCapacity& capacity) {
    GpuTextures result;
    std::vector<PendingImage> pending;
    std::map<std::pair<std::uint32_t, bool>, std::uint32_t> imageIndex;  // (image, srgb) ->
    std::vector<SamplerSettings> samplerSettings;

    // The placeholder keeps both arrays fully written for scenes without textures.
    static const TextureImage placeholder{"placeholder texture", 1, 1, false, {255, 255, 255, 255}};

    for (const Texture& texture : scene.textures) {
        if (texture.image >= scene.images.size()) {
            throw UserError(scene.name + ": a texture names image " +
                            std::to_string(texture.image) + " of " +
                            std::to_string(scene.images.size()));
        }
        const TextureImage& image = scene.images[texture.image];
        const std::size_t expected =
            std::size_t(image.width) * image.height * 4 * (image.sixteenBit ? 2 : 1);
        if (image.width == 0 || image.height == 0 || image.pixels.size() != expected) {
            throw UserError(image.source + ": decoded image has the wrong size");
        }
        // A 16-bit image has one format either way; its colour use is decoded on the CPU,
        // so the two uses stay distinct images.
        const auto key = std::make_pair(texture.image, texture.srgb);
        auto found = imageIndex.find(key);
        if (found == imageIndex.end()) {
            found = imageIndex.emplace(key, std::uint32_t(pending.size())).first;
            PendingImage p;
            p.source = &image;
            p.format = textureFormat(image, texture.srgb);
            p.levels.push_back(image.sixteenBit && texture.srgb
                                   ? decodedSixteenBitColour(image)
                                   : Level{image.width, image.height, image.pixels});
            pending.push_back(std::move(p));
        }
        const auto sampler =
            std::find(samplerSettings.begin(), samplerSettings.end(), texture.sampler);
        const auto samplerIndex = std::uint32_t(sampler - samplerSettings.begin());
        if (sampler == samplerSettings.end()) {
            samplerSettings.push_back(texture.sampler);
        }
        const GpuTextureRef element{found->second, samplerIndex};
        const auto same = std::find_if(
            result.elements.begin(), result.elements.end(), [&](const GpuTextureRef& e) {
                return e.image == element.image && e.sampler == element.sampler;
            });
        result.textures.push_back(std::uint32_t(same - result.elements.begin()));
        if (same == result.elements.end()) {
            result.elements.push_back(element);
        }
    }
    if (pending.empty()) {
        PendingImage p;
        p.source = &placeholder;
        p.format = VK_FORMAT_R8G8B8A8_UNORM;
        p.levels.push_back({1, 1, placeholder.pixels});
        pending.push_back(std::move(p));
    }
    if (samplerSettings.empty()) {
        samplerSettings.emplace_back();
    }
    if (result.elements.empty()) {
        result.elements.push_back({0, 0});
    }
    if (result.elements.size() > capacity.sceneTextures) {
        throw UserError(scene.name + ": " + std::to_string(result.elements.size()) +
                        " distinct textures; this device binds at most " +
                        std::to_string(capacity.sceneTextures));
    }

    VkDeviceSize stagingBytes = 0;
    double cpuMipMs = 0.0;
    for (PendingImage& p : pending) {
        const VkFormatFeatureFlags sampled =
            VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
        if (!formatHas(context, p.format, sampled)) {
            throw UserError(p.source->source + ": the Vulkan device cannot sample this format");
        }
        p.gpuMips = formatHas(context, p.format,
                              VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                  VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
        const std::uint32_t levels = mipLevelCount(p.levels[0].width, p.levels[0].height);
        if (!p.gpuMips) {
            const auto start = std::chrono::steady_clock::now();
            while (p.levels.size() < levels) {
                p.levels.push_back(halve(p.levels.back(), p.format));
            }
            cpuMipMs += millisecondsSince(start);
        }
        for (const Level& level : p.levels) {
            // Copies from a buffer need offsets that are multiples of the texel size.
            stagingBytes = (stagingBytes + 15) & ~VkDeviceSize(15);
            p.offsets.push_back(stagingBytes);
            stagingBytes += level.bytes.size();
        }
    }

    result.timings.cpuMipMs = cpuMipMs;
    const auto stagingStart = std::chrono::steady_clock::now();
    const vk::Buffer staging =
        vk::createBuffer(context, stagingBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                         vk::MemoryUse::HostUpload, scene.name + " texture staging");
    auto* bytes = static_cast<std::uint8_t*>(staging.mapped);
    for (std::size_t i = 0; i < pending.size(); ++i) {
        const PendingImage& p = pending[i];
        for (std::size_t l = 0; l < p.levels.size(); ++l) {
            std::memcpy(bytes + p.offsets[l], p.levels[l].bytes.data(), p.levels[l].bytes.size());
        }
        VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        if (p.gpuMips) {
            usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        }
        result.images.push_back(
            vk::createImage(context, {p.levels[0].width, p.levels[0].height}, p.format, usage,
                            VK_IMAGE_ASPECT_COLOR_BIT, p.source->source,
                            mipLevelCount(p.levels[0].width, p.levels[0].height)));
    }
    for (std::size_t s = 0; s < samplerSettings.size(); ++s) {
        result.samplers.push_back(createSampler(context, samplerSettings[s],
                                                scene.name + " sampler " + std::to_string(s)));
    }
    result.timings.stagingMs = millisecondsSince(stagingStart);
    // Two submissions, so that the load report can tell the copies from the mip chains.
    const auto copyStart = std::chrono::steady_clock::now();
    vk::submitAndWait(context, [&](VkCommandBuffer commands) {
        for (std::size_t i = 0; i < pending.size(); ++i) {
            recordImageCopies(commands, staging.get(), pending[i], result.images[i]);
        }
    });
    result.timings.copyMs = millisecondsSince(copyStart);
    const auto mipStart = std::chrono::steady_clock::now();
    vk::submitAndWait(context, [&](VkCommandBuffer commands) {
        for (std::size_t i = 0; i < pending.size(); ++i) {
            recordMipChain(commands, pending[i], result.images[i]);
            result.timings.gpuMips = result.timings.gpuMips || pending[i].gpuMips;
        }
    });
    result.timings.gpuMipMs = millisecondsSince(mipStart);
    return result;
}

}  // namespace shadelab
