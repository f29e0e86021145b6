#include "render/environment_resources.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include "shading/multiscatter.hpp"
#include "util/errors.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

namespace shadelab {

namespace {

constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
// log2(kEnvironmentWidth) + 1: down to 1 x 1.
constexpr std::uint32_t kEnvironmentLevels = 11;
static_assert((kEnvironmentWidth >> (kEnvironmentLevels - 1)) == 1);
// The shaders' table counts follow the registry's rows.
static_assert(SL_NDF_COUNT == std::uint32_t(Ndf::Gtr1) + 1);
static_assert(SL_MASKING_COUNT == std::uint32_t(Masking::SchlickGgx) + 1);
static_assert(SL_DIFFUSE_COUNT == std::uint32_t(DiffuseTerm::Burley) + 1);
// The CPU reference of multiple scattering interpolates the same table nodes.
static_assert(SL_ALBEDO_LUT_SIZE == reference::kAlbedoTableSize);
constexpr std::uint32_t kIrradianceSourceLevel = 3;  // 128 x 64 texels, summed exactly
constexpr std::uint32_t kPrefilterSamples = 512;
constexpr std::uint32_t kTableSamples = 2048;
// The source level whose width is SL_PREFILTER_WIDTH, read by the mirror level.
constexpr std::uint32_t kMirrorSourceLevel = 2;
static_assert((kEnvironmentWidth >> kMirrorSourceLevel) == SL_PREFILTER_WIDTH);

std::uint32_t groups(std::uint32_t size) {
    return (size + SL_PRECOMPUTE_GROUP_SIZE - 1) / SL_PRECOMPUTE_GROUP_SIZE;
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// A layout transition of some mips / layers of a colour image.
void transition(VkCommandBuffer commands, VkImage image, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess,
                VkImageSubresourceRange range = {VK_IMAGE_ASPECT_COLOR_BIT, 0,
                                                 VK_REMAINING_MIP_LEVELS, 0,
                                                 VK_REMAINING_ARRAY_LAYERS}) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = srcStage;
    barrier.srcAccessMask = srcAccess;
    barrier.dstStageMask = dstStage;
    barrier.dstAccessMask = dstAccess;
    barrier.oldLayout = from;
    barrier.newLayout = to;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = range;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(commands, &dependency);
}

// Readers of the finished images: the scene pass's fragment shaders and the compute shaders
// that read the environment.
constexpr VkPipelineStageFlags2 kReaders =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

// Before a compute shader overwrites an image that frames (or earlier computations) sampled:
// the reads must be done (an execution dependency suffices for write-after-read).
void toStorage(VkCommandBuffer commands, VkImage image, VkImageSubresourceRange range) {
    transition(commands, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
               kReaders, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
               VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, range);
}

// After it: its writes must be visible to every later sampling, in this or a later submission.
void toSampled(VkCommandBuffer commands, VkImage image, VkImageSubresourceRange range) {
    transition(commands, image, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
               kReaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, range);
}

VkImageSubresourceRange allOf() {
    return {VK_IMAGE_ASPECT_COLOR_BIT, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
}

Ndf ndfOf(ShadingModel model, const PbrTerms& terms) {
    return model == ShadingModel::BlinnPhong ? Ndf::BlinnPhong : effectiveTerms(model, terms).ndf;
}

}  // namespace

std::uint32_t albedoTableLayer(ShadingModel model, const PbrTerms& chosen) {
    if (model == ShadingModel::BlinnPhong) {
        return SL_ALBEDO_LUT_LAYER_BLINN_PHONG;
    }
    const PbrTerms terms = effectiveTerms(model, chosen);
    return SL_ALBEDO_LUT_LAYER(std::uint32_t(terms.ndf), std::uint32_t(terms.masking),
                               std::uint32_t(terms.diffuse));
}

EnvironmentResources::EnvironmentResources(const vk::Context& context, const ShaderCode& code)
    : context_(context) {
    const VkDevice device = context.device();
    VkFormatProperties properties{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), kFormat, &properties);
    canFilterFloat_ =
        (properties.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) != 0;
    const VkFilter filter = canFilterFloat_ ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;

    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = filter;
    samplerInfo.minFilter = filter;
    samplerInfo.mipmapMode =
        canFilterFloat_ ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    samplerInfo.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;  // around the vertical axis
    samplerInfo.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    samplerInfo.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    samplerInfo.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device, &samplerInfo, nullptr, &sampler));
    environmentSampler_ = {device, sampler};
    context.setName(sampler, "environment sampler");
    samplerInfo.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    samplerInfo.maxLod = 0.0f;
    VK_CHECK(vkCreateSampler(device, &samplerInfo, nullptr, &sampler));
    tableSampler_ = {device, sampler};
    context.setName(sampler, "albedo table sampler");

    const VkImageUsageFlags computed =
        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    environment_ =
        vk::createImage(context, {kEnvironmentWidth, kEnvironmentHeight}, kFormat,
                        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                        VK_IMAGE_ASPECT_COLOR_BIT, "environment map", kEnvironmentLevels);
    irradiance_ = vk::createImage(context, {SL_IRRADIANCE_WIDTH, SL_IRRADIANCE_WIDTH / 2}, kFormat,
                                  computed, VK_IMAGE_ASPECT_COLOR_BIT, "irradiance map");
    for (std::uint32_t ndf = 0; ndf < SL_NDF_COUNT; ++ndf) {
        const std::string name = "prefiltered radiance " + std::to_string(ndf);
        prefilteredMaps_[ndf] =
            vk::createImage(context, {SL_PREFILTER_WIDTH, SL_PREFILTER_WIDTH / 2}, kFormat,
                            computed, VK_IMAGE_ASPECT_COLOR_BIT, name, SL_PREFILTER_LEVELS);
        for (std::uint32_t level = 0; level < SL_PREFILTER_LEVELS; ++level) {
            VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
            viewInfo.image = prefilteredMaps_[ndf].get();
            viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
            viewInfo.format = kFormat;
            viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, 1};
            VkImageView view = VK_NULL_HANDLE;
            VK_CHECK(vkCreateImageView(device, &viewInfo, nullptr, &view));
            levelViews_[ndf][level] = {device, view};
            context.setName(view, name + " level " + std::to_string(level));
        }
    }
    albedoTables_ =
        vk::createImage(context, {SL_ALBEDO_LUT_SIZE, SL_ALBEDO_LUT_SIZE}, kFormat, computed,
                        VK_IMAGE_ASPECT_COLOR_BIT, "albedo tables", 1, SL_ALBEDO_LUT_LAYERS);

    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        // Its own rows (the models' deferred compute rows are the renderer's).
        if (shaders::kShaderModules[i].pipelines & shaders::kEnvironmentPipelines) {
            moduleOf({i}) = vk::createShaderModule(context, code[i],
                                                   std::string(shaders::kShaderModules[i].file));
        }
    }
    createPrecomputeLayout();
    clearAll();
}

void EnvironmentResources::createPrecomputeLayout() {
    const VkDescriptorSetLayoutBinding bindings[] = {
        {SL_BINDING_PRECOMPUTE_SOURCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
         VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {SL_BINDING_PRECOMPUTE_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1,
         VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
    };
    precomputeSetLayout_ = vk::createSetLayout(context_, bindings, "precompute set layout");
    const VkDescriptorSetLayout sets[] = {precomputeSetLayout_};
    precomputeLayout_ = vk::createPipelineLayout(
        context_, sets, {VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::PrecomputeConstants)},
        "precompute pipeline layout");

    // One set per output (irradiance, each level of each NDF, the tables), written once: the
    // images never change, only their contents.
    constexpr std::uint32_t kSets = 2 + SL_NDF_COUNT * SL_PREFILTER_LEVELS;
    const VkDescriptorPoolSize sizes[] = {
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSets},
        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kSets},
    };
    precomputePool_ =
        vk::createDescriptorPool(context_, kSets, sizes, "precompute descriptor pool");

    irradianceSet_ = allocateSet(irradiance_.view, "irradiance set");
    for (std::uint32_t ndf = 0; ndf < SL_NDF_COUNT; ++ndf) {
        for (std::uint32_t level = 0; level < SL_PREFILTER_LEVELS; ++level) {
            prefilterSets_[ndf][level] = allocateSet(levelViews_[ndf][level], "prefilter set");
        }
    }
    tableSet_ = allocateSet(albedoTables_.view, "albedo table set");
}

VkDescriptorSet EnvironmentResources::allocateSet(VkImageView output, const char* name) {
    const VkDescriptorSet set =
        vk::allocateSet(context_, precomputePool_, precomputeSetLayout_, name);
    const VkDescriptorImageInfo source = environmentImage();
    const VkDescriptorImageInfo target{VK_NULL_HANDLE, output, VK_IMAGE_LAYOUT_GENERAL};
    const VkWriteDescriptorSet writes[] = {
        vk::imageWrite(set, SL_BINDING_PRECOMPUTE_SOURCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                       source),
        vk::imageWrite(set, SL_BINDING_PRECOMPUTE_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                       target)};
    vkUpdateDescriptorSets(context_.device(), 2, writes, 0, nullptr);
    return set;
}

// Zeros in every image, in the layout the scene pass samples: the scene shaders' descriptors
// are valid from the start, with or without an environment.
void EnvironmentResources::clearAll() {
    vk::submitAndWait(context_, [&](VkCommandBuffer commands) {
        std::vector<VkImage> images = {environment_.get(), irradiance_.get(), albedoTables_.get()};
        for (const auto& map : prefilteredMaps_) {
            images.push_back(map.get());
        }
        const VkClearColorValue zero{};
        const VkImageSubresourceRange range = allOf();
        for (const VkImage image : images) {
            transition(commands, image, VK_IMAGE_LAYOUT_UNDEFINED,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                       VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT);
            vkCmdClearColorImage(commands, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1,
                                 &range);
            transition(commands, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT, kReaders,
                       VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        }
    });
}

VkPipeline EnvironmentResources::computePipeline(VkShaderModule module,
                                                 std::vector<std::uint32_t> constants,
                                                 const char* name) {
    std::vector<std::uint32_t> key = constants;
    key.push_back(module == prefilterShader_.get()    ? 0u
                  : module == irradianceShader_.get() ? 1u
                                                      : 2u);
    if (const auto found = pipelines_.find(key); found != pipelines_.end()) {
        return found->second;
    }
    vk::Unique<VkPipeline> pipeline = vk::createComputePipeline(
        context_, VK_NULL_HANDLE, precomputeLayout_, module, constants, name);
    return pipelines_.emplace(key, std::move(pipeline)).first->second;
}

void EnvironmentResources::setMap(const EnvironmentMap& map) {
    if (!canFilterFloat_) {
        throw UserError(
            "this device cannot filter 32-bit float images, which environment lighting needs");
    }
    const auto start = std::chrono::steady_clock::now();
    // The mip chain, by 2 x 2 box averages (the sizes halve exactly).
    std::vector<std::vector<glm::vec4>> levels{map.texels};
    for (std::uint32_t level = 1; level < kEnvironmentLevels; ++level) {
        const std::uint32_t w = std::max(kEnvironmentWidth >> level, 1u);
        const std::uint32_t h = std::max(kEnvironmentHeight >> level, 1u);
        const std::uint32_t pw = std::max(kEnvironmentWidth >> (level - 1), 1u);
        const std::uint32_t ph = std::max(kEnvironmentHeight >> (level - 1), 1u);
        const auto& previous = levels.back();
        std::vector<glm::vec4> next(std::size_t(w) * h);
        for (std::uint32_t y = 0; y < h; ++y) {
            for (std::uint32_t x = 0; x < w; ++x) {
                const std::uint32_t y1 = std::min(2 * y + 1, ph - 1);
                next[std::size_t(y) * w + x] =
                    0.25f * (previous[std::size_t(2 * y) * pw + 2 * x] +
                             previous[std::size_t(2 * y) * pw + 2 * x + 1] +
                             previous[std::size_t(y1) * pw + 2 * x] +
                             previous[std::size_t(y1) * pw + 2 * x + 1]);
            }
        }
        levels.push_back(std::move(next));
    }
    VkDeviceSize total = 0;
    for (const auto& level : levels) {
        total += level.size() * sizeof(glm::vec4);
    }
    const vk::Buffer staging = vk::createBuffer(context_, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                vk::MemoryUse::HostUpload, "environment staging");
    std::vector<VkBufferImageCopy> copies;
    VkDeviceSize offset = 0;
    for (std::uint32_t level = 0; level < kEnvironmentLevels; ++level) {
        std::memcpy(static_cast<std::byte*>(staging.mapped) + offset, levels[level].data(),
                    levels[level].size() * sizeof(glm::vec4));
        VkBufferImageCopy copy{};
        copy.bufferOffset = offset;
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        copy.imageExtent = {std::max(kEnvironmentWidth >> level, 1u),
                            std::max(kEnvironmentHeight >> level, 1u), 1};
        copies.push_back(copy);
        offset += levels[level].size() * sizeof(glm::vec4);
    }

    vk::submitAndWait(context_, [&](VkCommandBuffer commands) {
        // Earlier frames and computations sampled the old map: wait for them (WAR).
        transition(commands, environment_.get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kReaders, VK_ACCESS_2_NONE,
                   VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        vkCmdCopyBufferToImage(commands, staging.get(), environment_.get(),
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, std::uint32_t(copies.size()),
                               copies.data());
        // The copy must land before the irradiance shader below and every later frame read it.
        transition(commands, environment_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT, kReaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);

        computeIrradiance(commands);
    });
    prefiltered_.fill(false);
    hasMap_ = true;
    uploadMs_ = millisecondsSince(start);
}

// Records the irradiance map's computation from the environment map, which is sampled.
void EnvironmentResources::computeIrradiance(VkCommandBuffer commands) {
    toStorage(commands, irradiance_.get(), allOf());
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE,
                      computePipeline(irradianceShader_, {}, "irradiance pipeline"));
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, precomputeLayout_, 0, 1,
                            &irradianceSet_, 0, nullptr);
    gpu::PrecomputeConstants constants{};
    constants.size = {SL_IRRADIANCE_WIDTH, SL_IRRADIANCE_WIDTH / 2, 0, kIrradianceSourceLevel};
    vkCmdPushConstants(commands, precomputeLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       sizeof(constants), &constants);
    vkCmdDispatch(commands, groups(SL_IRRADIANCE_WIDTH), groups(SL_IRRADIANCE_WIDTH / 2), 1);
    toSampled(commands, irradiance_.get(), allOf());
}

void EnvironmentResources::replaceShaders(
    const std::vector<std::pair<shaders::ShaderId, std::vector<std::uint32_t>>>& replacements) {
    bool replaced = false;
    for (const auto& [id, spirv] : replacements) {
        if (!(id.info().pipelines & shaders::kEnvironmentPipelines)) {
            continue;
        }
        if (!replaced) {
            // Frames in flight sample the images these shaders write, and the pipelines
            // destroyed below may still run in none of them only once the device is idle.
            VK_CHECK(vkDeviceWaitIdle(context_.device()));
            replaced = true;
        }
        moduleOf(id) = vk::createShaderModule(context_, spirv, std::string(id.info().file));
    }
    if (!replaced) {
        return;
    }
    pipelines_.clear();
    prefiltered_.fill(false);
    tableReady_.fill(false);
    if (hasMap_) {
        vk::submitAndWait(context_, [&](VkCommandBuffer commands) { computeIrradiance(commands); });
    }
}

vk::Unique<VkShaderModule>& EnvironmentResources::moduleOf(shaders::ShaderId id) {
    if (id == shaders::shaderId("environment_prefilter.comp")) {
        return prefilterShader_;
    }
    if (id == shaders::shaderId("environment_irradiance.comp")) {
        return irradianceShader_;
    }
    if (id == shaders::shaderId("albedo_lut.comp")) {
        return tableShader_;
    }
    throw std::logic_error(std::string(id.info().file) + " is not an environment shader");
}

double EnvironmentResources::prefilter(Ndf ndf) {
    const auto start = std::chrono::steady_clock::now();
    const auto index = std::uint32_t(ndf);
    const VkImage image = prefilteredMaps_[index].get();
    const VkPipeline pipeline = computePipeline(prefilterShader_, {index}, "prefilter pipeline");
    vk::submitAndWait(context_, [&](VkCommandBuffer commands) {
        toStorage(commands, image, allOf());
        vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        for (std::uint32_t level = 0; level < SL_PREFILTER_LEVELS; ++level) {
            const std::uint32_t width = SL_PREFILTER_WIDTH >> level;
            const double t = double(level) / (SL_PREFILTER_LEVELS - 1);
            gpu::PrecomputeConstants constants{};
            constants.size = {width, width / 2, kPrefilterSamples, kMirrorSourceLevel};
            // Roughness of the level, and log2 of a level-0 texel's mean solid angle.
            constants.roughness = float(t * t);
            constants.log2TexelSolidAngle = float(std::log2(
                4.0 * std::numbers::pi / (double(kEnvironmentWidth) * kEnvironmentHeight)));
            vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, precomputeLayout_, 0,
                                    1, &prefilterSets_[index][level], 0, nullptr);
            vkCmdPushConstants(commands, precomputeLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                               sizeof(constants), &constants);
            vkCmdDispatch(commands, groups(width), groups(width / 2), 1);
        }
        toSampled(commands, image, allOf());
    });
    prefiltered_[index] = true;
    return millisecondsSince(start);
}

double EnvironmentResources::computeAlbedoTable(ShadingModel model, const PbrTerms& chosen) {
    const auto start = std::chrono::steady_clock::now();
    const std::uint32_t layer = albedoTableLayer(model, chosen);
    const PbrTerms terms = effectiveTerms(model, chosen);
    const bool pbr = model != ShadingModel::BlinnPhong;
    const VkPipeline pipeline =
        computePipeline(tableShader_,
                        {pbr ? 1u : 0u, std::uint32_t(terms.ndf), std::uint32_t(terms.masking),
                         std::uint32_t(terms.diffuse)},
                        "albedo table pipeline");
    // The storage view covers every layer, so every layer changes layout (keeping its
    // contents); the shader writes only `layer`.
    const VkImageSubresourceRange range = allOf();
    vk::submitAndWait(context_, [&](VkCommandBuffer commands) {
        toStorage(commands, albedoTables_.get(), range);
        vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, precomputeLayout_, 0, 1,
                                &tableSet_, 0, nullptr);
        gpu::PrecomputeConstants constants{};
        constants.size = {SL_ALBEDO_LUT_SIZE, SL_ALBEDO_LUT_SIZE, kTableSamples, layer};
        vkCmdPushConstants(commands, precomputeLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                           sizeof(constants), &constants);
        vkCmdDispatch(commands, groups(SL_ALBEDO_LUT_SIZE), groups(SL_ALBEDO_LUT_SIZE), 1);
        toSampled(commands, albedoTables_.get(), range);
    });
    tableReady_[layer] = true;
    return millisecondsSince(start);
}

double EnvironmentResources::prepare(const ShadingConfig& config, bool environmentLit) {
    const bool lit = environmentLit && hasMap_;
    const bool multiscatter =
        rowOf(config.model).microfacet && effectiveTerms(config.model, config.terms).multiscatter;
    double milliseconds = 0.0;
    const Ndf ndf = ndfOf(config.model, config.terms);
    if (lit && !prefiltered_[std::uint32_t(ndf)]) {
        milliseconds += prefilter(ndf);
    }
    if ((lit || multiscatter) && !tableReady_[albedoTableLayer(config.model, config.terms)]) {
        milliseconds += computeAlbedoTable(config.model, config.terms);
    }
    return milliseconds;
}

VkDescriptorImageInfo EnvironmentResources::environmentImage() const {
    return {environmentSampler_, environment_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}
VkDescriptorImageInfo EnvironmentResources::irradianceImage() const {
    return {environmentSampler_, irradiance_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}
VkDescriptorImageInfo EnvironmentResources::prefilteredImage(std::uint32_t ndf) const {
    return {environmentSampler_, prefilteredMaps_[ndf].view,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}
VkDescriptorImageInfo EnvironmentResources::albedoTableImage() const {
    return {tableSampler_, albedoTables_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}

}  // namespace shadelab
