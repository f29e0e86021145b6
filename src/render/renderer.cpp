#include "render/renderer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/cull_modes.hpp"
#include "render/frame_capture.hpp"
#include "render/msaa.hpp"
#include "render/vertex_layout.hpp"
#include "scene/scene.hpp"
#include "shading/tone_mapping.hpp"
#include "shared/gpu_types.h"
#include "vk/barriers.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/formats.hpp"
#include "vk/pipeline.hpp"

namespace shadelab {

namespace {

std::uint32_t u32(auto value) {
    return static_cast<std::uint32_t>(value);
}

// The scene pass's shader modules of a model: the files its registry row names, with the
// stage's extension (".vert" or ".frag").
// The row of the model's shader FILE.`extension`, its variant compiled with `define`.
shaders::ShaderId sceneShader(ShadingModel model, std::string_view extension,
                              std::string_view define = {}) {
    const std::string file = std::string(rowOf(model).shader) + std::string(extension);
    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        if (shaders::kShaderModules[i].file == file &&
            shaders::kShaderModules[i].define == define) {
            return {i};
        }
    }
    throw std::logic_error("no shader module " + file + " " + std::string(define) +
                           " in the shader table");
}

}  // namespace

namespace {
GpuScene timedUpload(const vk::Context& context, const Scene& scene,
                     const TextureCapacity& capacity, double& milliseconds) {
    const auto start = std::chrono::steady_clock::now();
    GpuScene gpuScene = uploadScene(context, scene, capacity);
    milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return gpuScene;
}
}  // namespace

Renderer::Renderer(const vk::Context& context, const Scene& scene, VkFormat outputFormat,
                   HdrPrecision precision, const ShaderCode& code, std::uint32_t samples)
    : context_(context),
      outputFormat_(outputFormat),
      precision_(precision),
      hdrFormat_(hdrFormatOf(precision)),
      textureCapacity_(textureCapacity(context)),
      sceneBindings_(sceneBindings(textureCapacity_)),
      scene_(timedUpload(context, scene, textureCapacity_, uploadMs_)),
      timer_(context, kFramesInFlight),
      environment_(context, code) {
    requireSampleCount(context, precision, kDepthFormat, samples);
    samples_ = VkSampleCountFlagBits(samples);
    visibilitySamplesSupported_ = supportsVisibilitySamples(context_, kVisibilityFormat, samples);
    const VkDevice device = context.device();
    VkPipelineCacheCreateInfo cacheInfo{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    VkPipelineCache cache = VK_NULL_HANDLE;
    VK_CHECK(vkCreatePipelineCache(device, &cacheInfo, nullptr, &cache));
    pipelineCache_ = {device, cache};

    // Every row but the environment's, which EnvironmentResources owns.
    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        if (!(shaders::kShaderModules[i].pipelines & shaders::kEnvironmentPipelines)) {
            modules_[i] = vk::createShaderModule(context, code[i],
                                                 std::string(shaders::kShaderModules[i].file));
        }
    }

    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = VK_FILTER_NEAREST;
    samplerInfo.minFilter = VK_FILTER_NEAREST;
    samplerInfo.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    samplerInfo.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    samplerInfo.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device, &samplerInfo, nullptr, &sampler));
    hdrSampler_ = {device, sampler};
    context.setName(sampler, "HDR sampler");

    VkFormatProperties hdrProperties{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), hdrFormat_, &hdrProperties);
    hdrStorage_ = (hdrProperties.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT) != 0;
    summarizeScene();

    createLayouts();
    createDeferredLayouts();
    createFrameSlots();
    if (!textureCapacity_.dynamicIndexing) {
        materialSets_ = createMaterialSets(context_, materialSetLayout_, scene_);
    }

    createOutputPipelines();
    createLightMarkerPipeline();
    createSkyboxPipeline();
}

void Renderer::createOutputPipelines() {
    vk::GraphicsPipelineDesc output;
    output.layout = outputPipelineLayout_;
    output.vertexShader = modules_[shaders::shaderId("fullscreen.vert").index];
    output.fragmentShader = modules_[shaders::shaderId("output.frag").index];
    output.colorFormat = outputFormat_;
    for (std::uint32_t mapper = 0; mapper < outputPipelines_.size(); ++mapper) {
        output.fragmentConstants = {vk::isSrgb(outputFormat_) ? 0u : 1u, mapper};
        outputPipelines_[mapper] = vk::createGraphicsPipeline(
            context_, pipelineCache_, output,
            "output pass pipeline (" + std::string(nameOf(toneMapperNames(), mapper)) + ")");
    }
}

void Renderer::createLightMarkerPipeline() {
    vk::GraphicsPipelineDesc markers;
    markers.layout = scenePipelineLayout_;
    markers.vertexShader = modules_[shaders::shaderId("light_marker.vert").index];
    markers.fragmentShader = modules_[shaders::shaderId("light_marker.frag").index];
    markers.colorFormat = hdrFormat_;
    markers.depthFormat = kDepthFormat;
    markers.samples = samples_;
    lightMarkerPipeline_ =
        vk::createGraphicsPipeline(context_, pipelineCache_, markers, "light marker pipeline");
    // The same markers into the deferred path's visibility image, where it can have these
    // samples: the same coverage and depth test, their IDs for colours. (Callers have retired
    // the old pipelines or wait for an idle device.)
    markerVisibilityPipeline_ = {};
    if (visibilitySamplesSupported_) {
        markers.fragmentShader =
            modules_[shaders::shaderId("light_marker.frag", shaders::kMarkerVisibility).index];
        markers.colorFormat = kVisibilityFormat;
        markerVisibilityPipeline_ = vk::createGraphicsPipeline(context_, pipelineCache_, markers,
                                                               "light marker visibility pipeline");
    }
}

void Renderer::createSkyboxPipeline() {
    // The skybox is drawn first, behind everything: it neither tests nor writes depth.
    vk::GraphicsPipelineDesc skybox;
    skybox.layout = scenePipelineLayout_;
    skybox.vertexShader = modules_[shaders::shaderId("fullscreen.vert").index];
    skybox.fragmentShader = modules_[shaders::shaderId("skybox.frag").index];
    skybox.colorFormat = hdrFormat_;
    skybox.depthFormat = kDepthFormat;
    skybox.depthTest = false;
    skybox.samples = samples_;
    skyboxPipeline_ =
        vk::createGraphicsPipeline(context_, pipelineCache_, skybox, "skybox pipeline");
}

void Renderer::setSampleCount(std::uint32_t samples) {
    if (samples == std::uint32_t(samples_)) {
        return;
    }
    requireSampleCount(context_, precision_, kDepthFormat, samples);
    // Frames in flight still use the pipelines and targets of the old count.
    context_.waitIdle();
    samples_ = VkSampleCountFlagBits(samples);
    visibilitySamplesSupported_ = supportsVisibilitySamples(context_, kVisibilityFormat, samples);
    scenePipelines_.clear();  // recreated on first use, for the new count
    visibilityPipelines_.clear();
    createLightMarkerPipeline();
    createSkyboxPipeline();
    // The targets follow in ensureTargets() at the next record(), whose check sees that
    // their sample count differs.
}

Renderer::~Renderer() {
    // Owned objects may still be used by frames in flight.
    vkDeviceWaitIdle(context_.device());
}

void Renderer::createLayouts() {
    // Set 0 of the scene pass: see sceneBindings() for what each binding holds and why.
    sceneSetLayout_ = createSceneSetLayout(context_, sceneBindings_);
    std::vector<VkDescriptorSetLayout> sceneSets = {sceneSetLayout_};
    if (!textureCapacity_.dynamicIndexing) {
        materialSetLayout_ = createMaterialSetLayout(context_);
        sceneSets.push_back(materialSetLayout_);
    }

    // Per draw: the material index and first triangle (the visibility pass's IDs) as push
    // constants; the draw's material itself is set 0's dynamic uniform buffer, at an offset
    // recordDraws() sets where the material changes.
    const VkPushConstantRange drawConstants{VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                            sizeof(gpu::DrawConstants)};
    scenePipelineLayout_ =
        vk::createPipelineLayout(context_, sceneSets, drawConstants, "scene pipeline layout");

    const VkDescriptorSetLayoutBinding outputBinding{SL_BINDING_HDR_IMAGE,
                                                     VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                     VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    outputSetLayout_ = vk::createSetLayout(context_, {&outputBinding, 1}, "output set layout");
    const VkDescriptorSetLayout outputSets[] = {outputSetLayout_};
    outputPipelineLayout_ = vk::createPipelineLayout(
        context_, outputSets, {VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::OutputConstants)},
        "output pipeline layout");

    std::vector<VkDescriptorPoolSize> sizes = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}};
    addPoolSizes(sceneBindings_, kFramesInFlight, sizes);
    descriptorPool_ =
        vk::createDescriptorPool(context_, kFramesInFlight + 1, sizes, "renderer descriptor pool");
}

void Renderer::createFrameSlots() {
    const VkDevice device = context_.device();
    for (std::uint32_t i = 0; i < kFramesInFlight; ++i) {
        FrameSlot& slot = slots_[i];
        const std::string suffix = " (frame " + std::to_string(i) + ")";
        slot.uniforms = vk::createBuffer(context_, sizeof(gpu::FrameUniforms),
                                         VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                         vk::MemoryUse::HostUpload, "frame uniforms" + suffix);
        static_assert(kMaxLights * sizeof(gpu::GpuLight) <= vk::kRequiredUniformBufferRange);
        slot.lights = vk::createBuffer(context_, kMaxLights * sizeof(gpu::GpuLight),
                                       VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                       vk::MemoryUse::HostUpload, "lights" + suffix);
        VkDescriptorSetLayout layout = sceneSetLayout_;
        VkDescriptorSetAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        allocateInfo.descriptorPool = descriptorPool_;
        allocateInfo.descriptorSetCount = 1;
        allocateInfo.pSetLayouts = &layout;
        VK_CHECK(vkAllocateDescriptorSets(device, &allocateInfo, &slot.set));
        context_.setName(slot.set, "scene set" + suffix);

        writeSceneSet(device, slot.set, sceneBindings_, sceneResources(slot), SceneSetWrite::All);
    }

    VkDescriptorSetLayout layout = outputSetLayout_;
    VkDescriptorSetAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocateInfo.descriptorPool = descriptorPool_;
    allocateInfo.descriptorSetCount = 1;
    allocateInfo.pSetLayouts = &layout;
    VK_CHECK(vkAllocateDescriptorSets(device, &allocateInfo, &outputSet_));
    context_.setName(outputSet_, "output set");
}

void Renderer::setEnvironment(const EnvironmentMap& map) {
    // Frames in flight may sample the current map.
    context_.waitIdle();
    environment_.setMap(map);
}

void Renderer::summarizeScene() {
    sceneTextureSlots_ = 0;
    for (const GpuScene::DrawState& state : scene_.materialStates) {
        sceneTextureSlots_ |= state.textureSlots;
    }
    sceneHasBlendedDraws_ =
        std::any_of(scene_.draws.begin(), scene_.draws.end(), [&](const DrawRange& draw) {
            return scene_.materialStates[draw.materialIndex].alphaMode == AlphaMode::Blend;
        });
}

void Renderer::setScene(const Scene& scene) {
    // Upload first: if it fails (out of memory) the current scene stays intact.
    GpuScene replacement = timedUpload(context_, scene, textureCapacity_, uploadMs_);
    context_.waitIdle();
    scene_ = std::move(replacement);
    for (FrameSlot& slot : slots_) {
        writeSceneSet(context_.device(), slot.set, sceneBindings_, sceneResources(slot),
                      SceneSetWrite::PerSceneOnly);
    }
    if (!textureCapacity_.dynamicIndexing) {
        materialSets_ = createMaterialSets(context_, materialSetLayout_, scene_);
    }
    summarizeScene();
    // The compute pipelines are specialised for the scene's texture slots.
    deferredPipelines_.clear();
    writeDeferredSet();
}

SceneSetResources Renderer::sceneResources(const FrameSlot& slot) const {
    return {slot.uniforms.get(), slot.lights.get(), scene_.materials.get(), &scene_.textures,
            &environment_};
}

void Renderer::ensureTargets(VkExtent2D extent) {
    if (hdr_.image && hdr_.extent.width == extent.width && hdr_.extent.height == extent.height &&
        targetSamples_ == samples_) {
        return;
    }
    // The old images may still be read by the frame in flight, and the output set is about
    // to be rewritten: both need an idle device. This happens only on resize.
    context_.waitIdle();
    // Storage: the deferred path's compute pass writes it.
    hdr_ = vk::createImage(context_, extent, hdrFormat_,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                               VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                               (hdrStorage_ ? VK_IMAGE_USAGE_STORAGE_BIT : 0),
                           VK_IMAGE_ASPECT_COLOR_BIT, "HDR scene image");
    // With MSAA the samples live only during the scene pass: rendered, resolved into hdr_,
    // then discarded (transient: tiled GPUs need not even back them with memory).
    msaaColor_ =
        samples_ == VK_SAMPLE_COUNT_1_BIT
            ? vk::Image{}
            : vk::createImage(
                  context_, extent, hdrFormat_,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                  VK_IMAGE_ASPECT_COLOR_BIT, "multisampled HDR scene image", 1, 1, samples_);
    depth_ =
        vk::createImage(context_, extent, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                        VK_IMAGE_ASPECT_DEPTH_BIT, "depth buffer", 1, 1, samples_);
    // With the scene pass's samples: the compute pass shades what each sample shows.
    visibility_ =
        visibilitySamplesSupported_
            ? vk::createImage(context_, extent, kVisibilityFormat,
                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT, "visibility image", 1, 1, samples_)
            : vk::Image{};
    // Every device can store to R8G8B8A8_UNORM (a format Vulkan requires for storage images).
    // Only where the deferred path can run (it writes hdr_ as a storage image).
    display_ = hdrStorage_ && visibility_.image
                   ? vk::createImage(context_, extent, VK_FORMAT_R8G8B8A8_UNORM,
                                     VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                     VK_IMAGE_ASPECT_COLOR_BIT, "display image")
                   : vk::Image{};
    for (std::size_t i = 0; i < gbuffer_.size(); ++i) {
        static constexpr const char* kNames[] = {"G-buffer position", "G-buffer normal",
                                                 "G-buffer colour"};
        gbuffer_[i] =
            visibility_.image && samples_ == VK_SAMPLE_COUNT_1_BIT
                ? vk::createImage(context_, extent, kGbufferFormat,
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT, kNames[i])
                : vk::Image{};
    }
    targetSamples_ = samples_;
    writeDeferredSet();
    const VkDescriptorImageInfo imageInfo{hdrSampler_, hdr_.view,
                                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkWriteDescriptorSet write = vk::imageWrite(
        outputSet_, SL_BINDING_HDR_IMAGE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, imageInfo);
    vkUpdateDescriptorSets(context_.device(), 1, &write, 0, nullptr);
}

VkPipeline Renderer::scenePipeline(const ShadingConfig& config, bool blended,
                                   std::uint32_t textureSlots) {
    const PbrTerms terms = effectiveTerms(config.model, config.terms);
    const PipelineKey key{config.model,  config.view,        terms.ndf, terms.masking,
                          terms.diffuse, terms.multiscatter, samples_,  blended,
                          textureSlots,  environmentLit_};
    if (const auto found = scenePipelines_.find(key); found != scenePipelines_.end()) {
        return found->second;
    }
    vk::GraphicsPipelineDesc desc;
    desc.layout = scenePipelineLayout_;
    desc.vertexShader = modules_[sceneShader(config.model, ".vert").index];
    desc.fragmentShader = modules_[sceneFragmentShader(config.model).index];
    // Term choices are specialization constants (SL_SPEC_VIEW, SL_SPEC_NDF, SL_SPEC_MASKING,
    // SL_SPEC_DIFFUSE, SL_SPEC_MULTISCATTER) whose values are the registry's enumerators
    // (shading_vocabulary.glsl is generated from them): the compiler removes the unused
    // variants, so no fragment branches on them. SL_SPEC_TEXTURE_CAPACITY sizes the texture
    // array; SL_SPEC_TEXTURE_SLOTS removes the lookups of slots the draw's material lacks, and
    // SL_SPEC_ENVIRONMENT the environment term of frames without one.
    desc.fragmentConstants = shadingConstants(config.view, terms, textureSlots);
    desc.vertexBindings = {{0, meshVertexStride(), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertexAttributes = meshVertexAttributes();
    desc.dynamicCullMode = true;
    desc.alphaBlend = blended;
    desc.colorFormat = hdrFormat_;
    desc.depthFormat = kDepthFormat;
    desc.samples = samples_;
    const std::string name = describeModel(config.model, terms) + " view " +
                             std::string(rowOf(config.view).name) + (blended ? " blended" : "") +
                             " slots " + std::to_string(textureSlots) + " pipeline";
    auto pipeline = vk::createGraphicsPipeline(context_, pipelineCache_, desc, name);
    const VkPipeline handle = pipeline;
    scenePipelines_.emplace(key, std::move(pipeline));
    return handle;
}

shaders::ShaderId Renderer::deferredShader(ShadingModel model, bool fragment) const {
    // Per-pixel texture indices need the device's support; without it, the variant without
    // textures (deferredUnavailableReason() keeps textured scenes forward then).
    const bool textured = context_.info().sampledImageArrayNonUniformIndexing;
    if (fragment) {
        return sceneShader(model, ".frag", shaders::kDeferredFragment);  // (untextured scenes)
    }
    if (samples_ != VK_SAMPLE_COUNT_1_BIT) {
        return sceneShader(model, ".frag",
                           textured ? shaders::kDeferredMsaa : shaders::kDeferredMsaaUntextured);
    }
    return sceneShader(model, ".frag",
                       textured ? shaders::kDeferred : shaders::kDeferredUntextured);
}

shaders::ShaderId Renderer::visibilityShader() const {
    return textureCapacity_.dynamicIndexing
               ? shaders::shaderId("visibility.frag")
               : shaders::shaderId("visibility.frag", shaders::kConstantTextureIndices);
}

std::vector<std::uint32_t> Renderer::shadingConstants(View view, const PbrTerms& terms,
                                                      std::uint32_t textureSlots) const {
    return {u32(view),
            u32(terms.ndf),
            u32(terms.masking),
            u32(terms.diffuse),
            textureCapacity_.textures,
            terms.multiscatter ? 1u : 0u,
            textureSlots,
            environmentLit_ ? 1u : 0u};
}

shaders::ShaderId Renderer::sceneFragmentShader(ShadingModel model) const {
    // Devices that cannot index sampler arrays dynamically get the constant-index variant.
    return sceneShader(
        model, ".frag",
        textureCapacity_.dynamicIndexing ? std::string_view{} : shaders::kConstantTextureIndices);
}

void Renderer::replaceShaders(
    const std::vector<std::pair<shaders::ShaderId, std::vector<std::uint32_t>>>& replacements) {
    // Modules first: creating them cannot disturb a frame in flight, and a pipeline keeps
    // no reference to the module it was created from, so the old modules can go at once.
    std::uint32_t affected = 0;
    for (const auto& [id, spirv] : replacements) {
        if (!(id.info().pipelines & shaders::kEnvironmentPipelines)) {
            modules_[id.index] =
                vk::createShaderModule(context_, spirv, std::string(id.info().file));
        }
        affected |= id.info().pipelines;
    }
    if (affected & shaders::kOutputPipeline) {
        for (vk::Unique<VkPipeline>& pipeline : outputPipelines_) {
            retire(std::move(pipeline));
        }
        createOutputPipelines();
    }
    if (affected & shaders::kLightMarkerPipeline) {
        retire(std::move(lightMarkerPipeline_));
        retire(std::move(markerVisibilityPipeline_));
        createLightMarkerPipeline();
    }
    if (affected & shaders::kSkyboxPipeline) {
        retire(std::move(skyboxPipeline_));
        createSkyboxPipeline();
    }
    if (affected & shaders::kEnvironmentPipelines) {
        environment_.replaceShaders(replacements);
    }
    // Scene pipelines are created on first use, as at start-up: the next record() builds
    // the ones it needs from the new modules. The deferred pass's compute pipelines are the
    // same models' (their .frag compiled as compute shaders).
    const auto retireAffected = [&](auto& pipelines, auto modelOf) {
        for (auto entry = pipelines.begin(); entry != pipelines.end();) {
            const ShadingModel model = modelOf(entry->first);
            const std::uint32_t uses = sceneShader(model, ".vert").info().pipelines |
                                       sceneFragmentShader(model).info().pipelines;
            if (uses & affected) {
                retire(std::move(entry->second));
                entry = pipelines.erase(entry);
            } else {
                ++entry;
            }
        }
    };
    retireAffected(scenePipelines_, [](const PipelineKey& key) { return std::get<0>(key); });
    retireAffected(deferredPipelines_,
                   [](const DeferredPipelineKey& key) { return std::get<0>(std::get<0>(key)); });
    if (affected & shaders::kVisibilityPipelines) {
        for (auto& entry : visibilityPipelines_) {
            retire(std::move(entry.second));
        }
        visibilityPipelines_.clear();
    }
}

void Renderer::retire(vk::Unique<VkPipeline> pipeline) {
    // Any slot may have a frame in flight that binds it.
    retired_.push_back({std::move(pipeline), (1u << kFramesInFlight) - 1});
}

void Renderer::releaseRetired(std::uint32_t slot) {
    // The caller of record() has waited for this slot's previous frame, so every frame this
    // slot ran before the pipeline retired is over; once that holds for every slot, no
    // frame that could bind the pipeline is left.
    for (RetiredPipeline& retired : retired_) {
        retired.slotsInFlight &= ~(1u << slot);
    }
    std::erase_if(retired_, [](const RetiredPipeline& r) { return r.slotsInFlight == 0; });
}

void Renderer::writeFrameData(FrameSlot& slot, const FrameInput& input) const {
    gpu::FrameUniforms uniforms{};
    uniforms.viewProjection = input.viewProjection;
    uniforms.cameraPosition = glm::vec4(input.cameraPosition, 1.0f);
    uniforms.ambient = glm::vec4(input.ambient, 0.0f);
    // The session never has more lights than kMaxLights (its rig's limit); more would overrun
    // the light buffer, so they are a bug of the caller, not something to clamp.
    if (input.lights.size() > kMaxLights) {
        throw std::logic_error("FrameInput has more than kMaxLights lights");
    }
    const std::size_t lightCount = input.lights.size();
    uniforms.lightCount = u32(lightCount);
    const glm::vec2 size(float(hdr_.extent.width), float(hdr_.extent.height));
    uniforms.viewport = glm::vec4(size, 1.0f / size);
    uniforms.inverseViewProjection = glm::inverse(input.viewProjection);
    // The shaders turn world directions by -rotation into the map's frame.
    const float angle = -glm::radians(input.environmentRotationDegrees);
    const bool lit = input.environmentLit && environment_.hasMap();
    uniforms.environment =
        glm::vec4(lit ? 1.0f : 0.0f, input.environmentIntensity, std::cos(angle), std::sin(angle));
    std::memcpy(slot.uniforms.mapped, &uniforms, sizeof(uniforms));

    auto* lights = static_cast<gpu::GpuLight*>(slot.lights.mapped);
    for (std::size_t i = 0; i < lightCount; ++i) {
        lights[i].position = glm::vec4(input.lights[i].position, 1.0f);
        lights[i].color = glm::vec4(input.lights[i].color, 0.0f);
    }
}

void Renderer::record(VkCommandBuffer commands, std::uint32_t slotIndex, const FrameInput& input,
                      const OutputTarget& target) {
    releaseRetired(slotIndex);
    ensureTargets(target.extent);
    // The first frame with a term choice computes its tables (cached afterwards).
    environment_.prepare(input.shading, input.environmentLit);
    if (input.splitRight) {
        environment_.prepare(*input.splitRight, input.environmentLit);
    }
    FrameSlot& slot = slots_[slotIndex];
    // Safe to overwrite: the caller waited for this slot's fence, so the GPU is done with it.
    writeFrameData(slot, input);
    sortDraws(input.cameraPosition);
    chooseCullModes(input);
    environmentLit_ = input.environmentLit && environment_.hasMap();
    lastPath_ = resolvePath(input.path, input.lights.size());
    countFallback(input.path);
    lastDeferredShading_ =
        lastPath_ == RenderPath::Deferred ? deferredShadingFor(input) : DeferredShading::Compute;
    // The fullscreen draw writes the HDR image only: the output pass follows it.
    lastOutputFused_ = lastPath_ == RenderPath::Deferred &&
                       lastDeferredShading_ == DeferredShading::Compute &&
                       canFuseOutput(input, target);
    timer_.begin(commands, slotIndex);
    if (lastPath_ == RenderPath::Deferred && lastDeferredShading_ == DeferredShading::Fragment) {
        recordGbufferPass(commands, slot);
        timer_.mark(commands, slotIndex, GpuTimer::kVisibilityPassEnd);
        recordDeferredFragmentShading(commands, slot, input);
        recordForwardOverlay(commands, slot, input);
    } else if (lastPath_ == RenderPath::Deferred) {
        recordVisibilityPass(commands, slot, input);
        timer_.mark(commands, slotIndex, GpuTimer::kVisibilityPassEnd);
        recordDeferredShading(commands, slot, input, target, lastOutputFused_);
        recordForwardOverlay(commands, slot, input);
    } else {
        timer_.mark(commands, slotIndex, GpuTimer::kVisibilityPassEnd);
        recordScenePass(commands, slot, input);
    }
    timer_.mark(commands, slotIndex, GpuTimer::kScenePassEnd);
    if (lastOutputFused_) {
        recordDisplayCopy(commands, target);
    } else {
        recordOutputPass(commands, target, outputConstants(input));
    }
    timer_.mark(commands, slotIndex, GpuTimer::kOutputPassEnd);
}

// Opaque (and alpha-masked) draws first, nearer ones first, so that the depth test rejects
// hidden fragments before they are shaded (the material test's ground would otherwise be
// shaded under every sphere); that order cannot change the image, only the work. Blended
// draws follow, farthest first, since each blends over what is behind it. Both orders are by
// distance to each draw's bounding-box centre (a large ground plane, whose box the camera is
// nearly inside, still goes after the objects standing on it).
void Renderer::sortDraws(const glm::vec3& camera) {
    const std::size_t count = scene_.draws.size();
    drawOrder_.resize(count);  // no allocation after the first frame of a scene
    drawDistance_.resize(count);
    for (std::uint32_t d = 0; d < count; ++d) {
        const Bounds& bounds = scene_.drawBounds[d];
        const glm::vec3 toCenter = bounds.center() - camera;
        drawDistance_[d] = glm::dot(toCenter, toCenter);
        drawOrder_[d] = d;
    }
    const auto blended = [&](std::uint32_t d) {
        return scene_.materialStates[scene_.draws[d].materialIndex].alphaMode == AlphaMode::Blend;
    };
    std::sort(drawOrder_.begin(), drawOrder_.end(), [&](std::uint32_t a, std::uint32_t b) {
        if (blended(a) != blended(b)) {
            return !blended(a);
        }
        return blended(a) ? drawDistance_[a] > drawDistance_[b]
                          : drawDistance_[a] < drawDistance_[b];
    });
    opaqueDrawCount_ = std::size_t(std::find_if(drawOrder_.begin(), drawOrder_.end(), blended) -
                                   drawOrder_.begin());
}

void Renderer::chooseCullModes(const FrameInput& input) {
    const Bounds nearRegion = nearRegionBounds(input.viewProjection, input.cameraPosition);
    drawCullModes_.resize(scene_.draws.size());  // no allocation after the first frame
    for (std::size_t d = 0; d < scene_.draws.size(); ++d) {
        const DrawRange& draw = scene_.draws[d];
        drawCullModes_[d] = cullModeFor(draw, scene_.materialStates[draw.materialIndex],
                                        scene_.drawBounds[d], nearRegion, input.backfaceCulling);
    }
}

void Renderer::recordDraws(VkCommandBuffer commands, VkDescriptorSet sceneSet,
                           const ShadingConfig* config, bool blended, std::size_t begin,
                           std::size_t end) {
    std::uint32_t boundMaterial = ~0u;
    std::uint32_t boundSlots = ~0u;
    AlphaMode boundAlpha = AlphaMode::Opaque;
    for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t d = drawOrder_[i];
        const DrawRange& draw = scene_.draws[d];
        // Each pipeline samples only the slots its material has maps in (draws are ordered by
        // distance, not by this, so textured scenes switch pipelines between draws).
        const GpuScene::DrawState& state = scene_.materialStates[draw.materialIndex];
        if (state.textureSlots != boundSlots || state.alphaMode != boundAlpha) {
            vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS,
                              config ? scenePipeline(*config, blended, state.textureSlots)
                                     : visibilityPipeline(state.textureSlots,
                                                          state.alphaMode == AlphaMode::Mask));
            boundSlots = state.textureSlots;
            boundAlpha = state.alphaMode;
        }
        if (draw.materialIndex != boundMaterial) {
            // The draw's material as a uniform buffer (SL_BINDING_DRAW_MATERIAL): a new
            // dynamic offset into the materials' buffer, no descriptor write.
            const std::uint32_t offset = draw.materialIndex * SL_MATERIAL_STRIDE;
            vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, scenePipelineLayout_,
                                    0, 1, &sceneSet, 1, &offset);
            if (!materialSets_.sets.empty()) {
                // Devices without dynamic indexing: the material's own textures.
                vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS,
                                        scenePipelineLayout_, SL_SET_MATERIAL, 1,
                                        &materialSets_.sets[draw.materialIndex], 0, nullptr);
            }
            boundMaterial = draw.materialIndex;
        }
        // Single-sided materials and closed meshes seen from outside (cullModeFor).
        vkCmdSetCullMode(commands, drawCullModes_[d]);
        const gpu::DrawConstants constants{draw.materialIndex, draw.firstIndex / 3};
        vkCmdPushConstants(commands, scenePipelineLayout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(constants), &constants);
        vkCmdDrawIndexed(commands, draw.indexCount, 1, draw.firstIndex, 0, 0);
    }
}

int Renderer::splitColumn(const FrameInput& input) const {
    const float position = std::clamp(input.splitPosition, 0.0f, 1.0f);
    return int(std::lround(position * float(hdr_.extent.width)));
}

gpu::OutputConstants Renderer::outputConstants(const FrameInput& input) const {
    return {input.splitRight ? splitColumn(input) : -1, std::uint32_t(input.display.toneMapper),
            std::exp2(input.display.exposure)};
}

std::size_t Renderer::imageParts(const FrameInput& input, Parts& parts) const {
    std::size_t partCount = 0;
    const std::uint32_t width = hdr_.extent.width;
    const std::uint32_t height = hdr_.extent.height;
    if (input.splitRight) {
        const auto column = std::uint32_t(splitColumn(input));
        if (column > 0) {
            parts[partCount++] = {&input.shading, {{0, 0}, {column, height}}};
        }
        if (column < width) {
            parts[partCount++] = {&*input.splitRight,
                                  {{std::int32_t(column), 0}, {width - column, height}}};
        }
    } else {
        parts[partCount++] = {&input.shading, {{0, 0}, hdr_.extent}};
    }
    return partCount;
}

void Renderer::recordScenePass(VkCommandBuffer commands, const FrameSlot& slot,
                               const FrameInput& input) {
    // Each half of a split view draws the scene with its own pipeline inside its own scissor
    // rectangle, so neither half pays for the other's shading.
    Parts parts{};
    const std::size_t partCount = imageParts(input, parts);
    if (msaaColor_.image) {
        // The previous frame's scene pass wrote (and resolved) these samples: its writes
        // finish before this frame's clear. Old contents are discarded.
        vk::barrier(
            commands,
            {{msaaColor_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT}});
    }
    vk::barrier(
        commands,
        {// The previous frame's output pass (and any readback copy) read this image:
         // wait for those reads before overwriting it (by the draws, or by the MSAA
         // resolve, which also writes in the colour-attachment-output stage). Old contents
         // are discarded.
         {hdr_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
         // The previous frame's depth writes must finish before this frame clears it.
         {depth_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
          VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
              VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
          VK_IMAGE_ASPECT_DEPTH_BIT}});

    VkRenderingAttachmentInfo color =
        vk::colorAttachment(hdr_.view, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
    if (msaaColor_.image) {
        // Render the samples, average them into hdr_ at the end of the pass, keep only that.
        color.imageView = msaaColor_.view;
        color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = hdr_.view;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    // Alpha 0 marks pixels without geometry (tests use it as a coverage mask).
    color.clearValue.color = {{input.background.r, input.background.g, input.background.b, 0.0f}};
    beginScenePass(commands, slot, color, VK_ATTACHMENT_LOAD_OP_CLEAR,
                   VK_ATTACHMENT_STORE_OP_DONT_CARE);
    if (input.skybox && input.environmentLit && environment_.hasMap() &&
        input.shading.view == View::Final) {
        const VkRect2D everything{{0, 0}, hdr_.extent};
        vkCmdSetScissor(commands, 0, 1, &everything);
        vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, skyboxPipeline_);
        vkCmdDraw(commands, 3, 1, 0, 0);
    }
    for (std::size_t p = 0; p < partCount; ++p) {
        vkCmdSetScissor(commands, 0, 1, &parts[p].scissor);
        recordDraws(commands, slot.set, parts[p].config, false, 0, opaqueDrawCount_);
        if (hasBlendedDraws()) {
            recordDraws(commands, slot.set, parts[p].config, true, opaqueDrawCount_,
                        drawOrder_.size());
        }
    }
    const VkRect2D fullScissor{{0, 0}, hdr_.extent};
    vkCmdSetScissor(commands, 0, 1, &fullScissor);
    if (drawsLightMarkers(input)) {
        recordLightMarkers(commands, lightMarkerPipeline_, input);
    }
    vkCmdEndRendering(commands);
}

void Renderer::recordLightMarkers(VkCommandBuffer commands, VkPipeline pipeline,
                                  const FrameInput& input) const {
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdDraw(commands, 6, u32(input.lights.size()), 0, 0);
}

// Begins rendering over the whole HDR extent into `color` and the depth image (cleared to
// 1 where loaded with CLEAR), with the scene's viewport, frame set, vertices and indices bound.
void Renderer::beginScenePass(VkCommandBuffer commands, const FrameSlot& slot,
                              std::span<const VkRenderingAttachmentInfo> colors,
                              VkAttachmentLoadOp depthLoad, VkAttachmentStoreOp depthStore) const {
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = depth_.view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = depthLoad;
    depth.storeOp = depthStore;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, hdr_.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = std::uint32_t(colors.size());
    rendering.pColorAttachments = colors.data();
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(commands, &rendering);
    // A negative viewport height flips Y so that world +Y is up on screen with glm's
    // right-handed, OpenGL-style projection.
    const VkViewport viewport{
        0.0f, float(hdr_.extent.height), float(hdr_.extent.width), -float(hdr_.extent.height), 0.0f,
        1.0f};
    vkCmdSetViewport(commands, 0, 1, &viewport);
    // (recordDraws() binds the set again at each draw's material.)
    const std::uint32_t firstMaterial = 0;
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, scenePipelineLayout_, 0, 1,
                            &slot.set, 1, &firstMaterial);
    const VkDeviceSize offset = 0;
    const VkBuffer vertexBuffer = scene_.vertices.get();
    vkCmdBindVertexBuffers(commands, 0, 1, &vertexBuffer, &offset);
    vkCmdBindIndexBuffer(commands, scene_.indices.get(), 0, VK_INDEX_TYPE_UINT32);
}

void Renderer::recordOutputPass(VkCommandBuffer commands, const OutputTarget& target,
                                const gpu::OutputConstants& output) {
    vk::barrier(
        commands,
        {// The scene pass's colour writes must be visible to the output pass's reads.
         {hdr_.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
         // The target's previous use (presentation, readback) must be over before
         // it is overwritten; its old contents are discarded.
         {target.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          target.previousUseStages, target.previousWrites(),
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT}});

    const VkRenderingAttachmentInfo color =  // every pixel is written: nothing to load
        vk::colorAttachment(target.view, VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                            VK_ATTACHMENT_STORE_OP_STORE);
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, target.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    vkCmdBeginRendering(commands, &rendering);
    const VkViewport viewport{0.0f, 0.0f, float(target.extent.width), float(target.extent.height),
                              0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, target.extent};
    vkCmdSetViewport(commands, 0, 1, &viewport);
    vkCmdSetScissor(commands, 0, 1, &scissor);
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      outputPipelines_.at(output.toneMapper));
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, outputPipelineLayout_, 0, 1,
                            &outputSet_, 0, nullptr);
    vkCmdPushConstants(commands, outputPipelineLayout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(output), &output);
    vkCmdDraw(commands, 3, 1, 0, 0);
    vkCmdEndRendering(commands);
}

ReadbackSource Renderer::hdrReadbackSource() const {
    // The output pass has sampled the image; the copy only reads too, but the layout
    // changes, which must wait for those reads.
    return {hdr_.get(),
            hdr_.extent,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
            VK_ACCESS_2_NONE,
            false};
}

}  // namespace shadelab
