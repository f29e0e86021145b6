// The deferred render path (README, "Render paths"): a visibility pass rasterises the opaque
// and alpha-masked draws into triangle + 1 per pixel (per sample, with MSAA) with a trivial
// fragment shader, and the light markers into IDs of their own where the scene has no
// blended draws; then one compute dispatch per part of the image shades every pixel once
// (with MSAA, once per triangle among its samples) with the model's own fragment code (its
// .frag compiled as a compute shader, fragment_common.glsl), and blended draws (then the
// markers) are drawn forward over the result. On GPUs whose graphics work runs on a few of
// their units (the NVIDIA H100), the shading then runs on all of them, and no fragment is
// shaded that a nearer one hides. Its G-buffer form (DeferredShading::Fragment, CPU devices)
// stores the interpolated inputs instead of the triangle and shades them in a fullscreen
// draw whose depth test skips the pixels without geometry.
#include <array>
#include <atomic>
#include <iterator>
#include <string>

#include "render/msaa.hpp"
#include "render/renderer.hpp"
#include "render/vertex_layout.hpp"
#include "shared/gpu_types.h"
#include "util/errors.hpp"
#include "vk/barriers.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"
#include "vk/pipeline.hpp"

namespace shadelab {

namespace {

std::uint32_t groupsFor(std::uint32_t pixels) {
    return (pixels + SL_DEFERRED_GROUP_SIZE - 1) / SL_DEFERRED_GROUP_SIZE;
}

}  // namespace

std::string_view Renderer::deferredUnavailableReason() const {
    const vk::DeviceInfo& device = context_.info();
    if (!visibilitySamplesSupported_) {
        return "the device cannot render and sample the visibility image with this many "
               "samples (use --msaa 1)";
    }
    if (samples_ != VK_SAMPLE_COUNT_1_BIT && sceneHasBlendedDraws_) {
        return "with MSAA, its blended materials would be drawn over the shaded image without "
               "the samples (use --msaa 1)";
    }
    if (scene_.triangleCount >= kMaxDeferredTriangles) {
        return "the scene has more triangles than the visibility image's IDs number "
               "(16,775,167)";
    }
    if (!device.geometryShader) {
        return "the device lacks geometryShader, which the visibility pass's primitive ID needs";
    }
    if (!device.storageImageWriteWithoutFormat) {
        return "the device lacks shaderStorageImageWriteWithoutFormat";
    }
    if (!hdrStorage_) {
        return "the device cannot write the HDR format as a storage image";
    }
    if (sceneTextureSlots_ != 0 && !device.sampledImageArrayNonUniformIndexing) {
        return "the scene has textures, and the device cannot index them per pixel "
               "(shaderSampledImageArrayNonUniformIndexing)";
    }
    return {};
}

namespace {
std::atomic<std::uint64_t> fallbacks{0};
}  // namespace

std::uint64_t Renderer::deferredFallbacks() {
    return fallbacks.load();
}

void Renderer::countFallback(RenderPath requested) const {
    if (requested == RenderPath::Deferred && lastPath_ != RenderPath::Deferred) {
        ++fallbacks;
    }
}

void Renderer::requirePath(RenderPath requested) const {
    if (requested != RenderPath::Deferred) {
        return;
    }
    if (const std::string_view reason = deferredUnavailableReason(); !reason.empty()) {
        throw UserError("--path deferred: the deferred path cannot render this: " +
                        std::string(reason));
    }
}

RenderPath Renderer::resolvePath(RenderPath requested, std::size_t lightCount) const {
    if (requested == RenderPath::Forward || !deferredUnavailableReason().empty()) {
        return RenderPath::Forward;
    }
    if (requested == RenderPath::Deferred) {
        return RenderPath::Deferred;
    }
    // Auto: forward everywhere for now. On CPU devices the deferred path is slower (they run
    // fragment and compute shaders on the same cores, and front-to-back drawing already
    // shades each pixel about once); on GPUs it has not yet been measured or run against the
    // references (docs/PERFORMANCE.md, "Render paths"), so it is asked for by name.
    (void)lightCount;
    return RenderPath::Forward;
}

void Renderer::createDeferredLayouts() {
    // The compute pass reads the first six; the fullscreen draw's fragment stage
    // (DeferredShading::Fragment) the G-buffer and the material array (gpu_textures.cpp
    // leaves room for them in the fragment stage's limits). Both push the constants.
    constexpr VkShaderStageFlags shading =
        VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    constexpr VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorSetLayoutBinding bindings[] = {
        {SL_BINDING_VISIBILITY, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, compute, nullptr},
        {SL_BINDING_DEFERRED_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, compute, nullptr},
        {SL_BINDING_VERTICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
        {SL_BINDING_INDICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
        {SL_BINDING_TRIANGLE_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
        {SL_BINDING_DISPLAY_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1,
         VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {SL_BINDING_GBUFFER_POSITION, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {SL_BINDING_GBUFFER_NORMAL, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {SL_BINDING_GBUFFER_COLOR, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {SL_BINDING_MATERIAL_ARRAY, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    };
    deferredSetLayout_ = vk::createSetLayout(context_, bindings, "deferred set layout");

    // Set 0 is the scene pass's (the model's resources); set 1 the pass's own.
    const VkDescriptorSetLayout sets[] = {sceneSetLayout_, deferredSetLayout_};
    deferredPipelineLayout_ = vk::createPipelineLayout(
        context_, sets, {shading, 0, sizeof(gpu::DeferredConstants)}, "deferred pipeline layout");

    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 2},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3},
                                          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}};
    deferredPool_ = vk::createDescriptorPool(context_, 1, sizes, "deferred descriptor pool");
    deferredSet_ = vk::allocateSet(context_, deferredPool_, deferredSetLayout_, "deferred set");
}

void Renderer::writeDeferredSet() {
    // Called with the device idle (resize, scene change). Before the first frame's targets
    // exist there are no images to write, and no frame reads the set.
    if (!visibility_.image || !display_.image) {  // (display_ exists where the path can run)
        return;
    }
    const VkDescriptorImageInfo visibility{hdrSampler_, visibility_.view,
                                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkDescriptorImageInfo output{VK_NULL_HANDLE, hdr_.view, VK_IMAGE_LAYOUT_GENERAL};
    const VkDescriptorImageInfo display{VK_NULL_HANDLE, display_.view, VK_IMAGE_LAYOUT_GENERAL};
    const VkDescriptorBufferInfo vertices{scene_.vertices.get(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo indices{scene_.indices.get(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo triangleMaterials{scene_.triangleMaterials.get(), 0,
                                                   VK_WHOLE_SIZE};
    constexpr VkDescriptorType kStorageImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    constexpr VkDescriptorType kStorageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    const VkWriteDescriptorSet writes[] = {
        vk::imageWrite(deferredSet_, SL_BINDING_VISIBILITY,
                       VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, visibility),
        vk::imageWrite(deferredSet_, SL_BINDING_DEFERRED_OUTPUT, kStorageImage, output),
        vk::bufferWrite(deferredSet_, SL_BINDING_VERTICES, kStorageBuffer, vertices),
        vk::bufferWrite(deferredSet_, SL_BINDING_INDICES, kStorageBuffer, indices),
        vk::bufferWrite(deferredSet_, SL_BINDING_TRIANGLE_MATERIALS, kStorageBuffer,
                        triangleMaterials),
        vk::imageWrite(deferredSet_, SL_BINDING_DISPLAY_OUTPUT, kStorageImage, display)};
    vkUpdateDescriptorSets(context_.device(), std::uint32_t(std::size(writes)), writes, 0, nullptr);
    if (!gbuffer_[0].image) {  // (MSAA: the fragment-stage shading does not run)
        return;
    }
    constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorImageInfo position{hdrSampler_, gbuffer_[0].view,
                                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkDescriptorImageInfo normal{hdrSampler_, gbuffer_[1].view,
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkDescriptorImageInfo color{hdrSampler_, gbuffer_[2].view,
                                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    // The buffer holds at least the uniform array's SL_MAX_UNIFORM_MATERIALS (uploadScene).
    const VkDescriptorBufferInfo materialArray{scene_.materials.get(), 0,
                                               SL_MAX_UNIFORM_MATERIALS * SL_MATERIAL_STRIDE};
    const VkWriteDescriptorSet gbufferWrites[] = {
        vk::imageWrite(deferredSet_, SL_BINDING_GBUFFER_POSITION, kSampled, position),
        vk::imageWrite(deferredSet_, SL_BINDING_GBUFFER_NORMAL, kSampled, normal),
        vk::imageWrite(deferredSet_, SL_BINDING_GBUFFER_COLOR, kSampled, color),
        vk::bufferWrite(deferredSet_, SL_BINDING_MATERIAL_ARRAY, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                        materialArray)};
    vkUpdateDescriptorSets(context_.device(), std::uint32_t(std::size(gbufferWrites)),
                           gbufferWrites, 0, nullptr);
}

VkPipeline Renderer::visibilityPipeline(std::uint32_t textureSlots, bool alphaTest) {
    // Only the alpha test samples textures: other materials share one pipeline.
    const bool gbuffer = lastDeferredShading_ == DeferredShading::Fragment;
    const std::tuple key{alphaTest ? textureSlots : 0u, alphaTest, gbuffer};
    if (const auto found = visibilityPipelines_.find(key); found != visibilityPipelines_.end()) {
        return found->second;
    }
    vk::GraphicsPipelineDesc desc;
    desc.layout = scenePipelineLayout_;
    desc.vertexShader = modules_[shaders::shaderId("visibility.vert").index];
    desc.fragmentShader =
        modules_[gbuffer ? shaders::shaderId("visibility.frag", shaders::kGbufferPass).index
                         : visibilityShader().index];
    // fragment_common.glsl's constants (the view is unused), then SL_SPEC_ALPHA_TEST.
    std::vector<std::uint32_t> constants = shadingConstants(View::Final, {}, std::get<0>(key));
    constants.resize(SL_SPEC_ALPHA_TEST + 1, 0u);
    constants[SL_SPEC_ALPHA_TEST] = alphaTest ? 1u : 0u;
    desc.fragmentConstants = constants;
    desc.vertexBindings = {{0, meshVertexStride(), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertexAttributes = meshVertexAttributes();
    desc.dynamicCullMode = true;
    desc.colorFormat = gbuffer ? kGbufferFormat : kVisibilityFormat;
    if (gbuffer) {
        desc.extraColorFormats = {kGbufferFormat, kGbufferFormat};
    }
    desc.depthFormat = kDepthFormat;
    desc.samples = samples_;
    auto pipeline = vk::createGraphicsPipeline(
        context_, pipelineCache_, desc,
        std::string(gbuffer ? "G-buffer pipeline" : "visibility pipeline") +
            (alphaTest ? " alpha-tested slots " : " ") + std::to_string(std::get<0>(key)));
    const VkPipeline handle = pipeline;
    visibilityPipelines_.emplace(key, std::move(pipeline));
    return handle;
}

VkPipeline Renderer::deferredPipeline(const ShadingConfig& config, std::uint32_t displayOutput) {
    const PbrTerms terms = effectiveTerms(config.model, config.terms);
    const DeferredPipelineKey key{
        PipelineKey{config.model, config.view, terms.ndf, terms.masking, terms.diffuse,
                    terms.multiscatter, samples_, false, sceneTextureSlots_, environmentLit_},
        displayOutput, false};
    if (const auto found = deferredPipelines_.find(key); found != deferredPipelines_.end()) {
        return found->second;
    }
    // The scene's materials may use any of its slots at any pixel: the union of them.
    std::vector<std::uint32_t> constants = shadingConstants(config.view, terms, sceneTextureSlots_);
    constants.resize(SL_SPEC_VISIBILITY_SAMPLES + 1, 0u);
    constants[SL_SPEC_DISPLAY_OUTPUT] = displayOutput;
    constants[SL_SPEC_VISIBILITY_SAMPLES] = std::uint32_t(samples_);
    auto pipeline = vk::createComputePipeline(
        context_, pipelineCache_, deferredPipelineLayout_,
        modules_[deferredShader(config.model, false).index], constants,
        "deferred " + describeModel(config.model, terms) + " view " +
            std::string(rowOf(config.view).name) +
            (displayOutput != 0 ? " fused output " + std::to_string(displayOutput - 1) : "") +
            (samples_ != VK_SAMPLE_COUNT_1_BIT ? " " + std::to_string(samples_) + " samples" : "") +
            " pipeline");
    const VkPipeline handle = pipeline;
    deferredPipelines_.emplace(key, std::move(pipeline));
    return handle;
}

VkPipeline Renderer::deferredFragmentPipeline(const ShadingConfig& config) {
    const PbrTerms terms = effectiveTerms(config.model, config.terms);
    const DeferredPipelineKey key{
        PipelineKey{config.model, config.view, terms.ndf, terms.masking, terms.diffuse,
                    terms.multiscatter, samples_, false, sceneTextureSlots_, environmentLit_},
        0u, true};
    if (const auto found = deferredPipelines_.find(key); found != deferredPipelines_.end()) {
        return found->second;
    }
    vk::GraphicsPipelineDesc desc;
    desc.layout = deferredPipelineLayout_;
    desc.vertexShader = modules_[shaders::shaderId("fullscreen.vert").index];
    desc.fragmentShader = modules_[deferredShader(config.model, true).index];
    std::vector<std::uint32_t> constants = shadingConstants(config.view, terms, sceneTextureSlots_);
    constants.resize(SL_SPEC_VISIBILITY_SAMPLES + 1, 0u);
    constants[SL_SPEC_VISIBILITY_SAMPLES] = 1u;
    desc.fragmentConstants = constants;
    desc.colorFormat = hdrFormat_;
    // Drawn at depth 1 (the viewport's depth range, recordDeferredFragmentShading()) against
    // the G-buffer pass's depth, cleared to 1, which the scene's LESS test never stores:
    // exactly the pixels with geometry pass, before their fragments are shaded.
    desc.depthFormat = kDepthFormat;
    desc.depthCompare = VK_COMPARE_OP_GREATER;
    desc.depthWrite = false;
    auto pipeline = vk::createGraphicsPipeline(
        context_, pipelineCache_, desc,
        "deferred fragment " + describeModel(config.model, terms) + " view " +
            std::string(rowOf(config.view).name) + " pipeline");
    const VkPipeline handle = pipeline;
    deferredPipelines_.emplace(key, std::move(pipeline));
    return handle;
}

bool Renderer::gbufferCanShade(const ShadingConfig& config) {
    // The G-buffer holds no texture coordinate or tangent.
    return config.view != View::Uv && config.view != View::Tangent &&
           config.view != View::Bitangent;
}

DeferredShading Renderer::deferredShadingFor(const FrameInput& input) const {
    // The G-buffer holds one sample a pixel, no texture coordinates (untextured scenes), and
    // materials a uniform array can index.
    const bool possible = gbuffer_[0].image && sceneTextureSlots_ == 0 &&
                          scene_.materialCount <= SL_MAX_UNIFORM_MATERIALS &&
                          context_.info().limits.maxUniformBufferRange >=
                              SL_MAX_UNIFORM_MATERIALS * SL_MATERIAL_STRIDE &&
                          gbufferCanShade(input.shading) &&
                          (!input.splitRight || gbufferCanShade(*input.splitRight));
    if (!possible || input.deferredShading == DeferredShading::Compute) {
        return DeferredShading::Compute;
    }
    if (input.deferredShading == DeferredShading::Fragment ||
        context_.info().type == VK_PHYSICAL_DEVICE_TYPE_CPU) {
        return DeferredShading::Fragment;
    }
    return DeferredShading::Compute;
}

void Renderer::recordVisibilityPass(VkCommandBuffer commands, const FrameSlot& slot,
                                    const FrameInput& input) {
    vk::barrier(
        commands,
        {// The previous frame's compute pass read it; old contents are discarded.
         {visibility_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
         // The previous frame's depth tests and writes must finish before this frame clears it.
         {depth_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
              VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
              VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
          VK_IMAGE_ASPECT_DEPTH_BIT}});

    VkRenderingAttachmentInfo color = vk::colorAttachment(
        visibility_.view, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
    color.clearValue.color.float32[0] = 0.0f;  // no geometry
    // The depth is kept where the forward overlay follows and tests against it; otherwise it
    // is not stored (with 4x MSAA, 16 bytes a pixel the graphics units need not write).
    beginScenePass(commands, slot, color, VK_ATTACHMENT_LOAD_OP_CLEAR,
                   needsForwardOverlay(input) ? VK_ATTACHMENT_STORE_OP_STORE
                                              : VK_ATTACHMENT_STORE_OP_DONT_CARE);
    const VkRect2D everything{{0, 0}, hdr_.extent};
    vkCmdSetScissor(commands, 0, 1, &everything);
    // One pass for both parts of a split view: which triangle covers a pixel does not depend
    // on the shading. Blended draws are not in it: they are drawn forward afterwards. Light
    // markers are, after the opaque draws as on the forward path, unless blended draws come
    // between them there (markersInOverlay).
    recordDraws(commands, slot.set, nullptr, false, 0, opaqueDrawCount_);
    if (drawsLightMarkers(input) && !markersInOverlay(input)) {
        recordLightMarkers(commands, markerVisibilityPipeline_, input);
    }
    vkCmdEndRendering(commands);
}

bool Renderer::canFuseOutput(const FrameInput& input, const OutputTarget& target) const {
    if (input.fusedOutput == FusedOutput::Off || !display_.image || !target.copyDestination ||
        needsForwardOverlay(input) || target.extent.width != hdr_.extent.width ||
        target.extent.height != hdr_.extent.height) {
        return false;
    }
    // The display image holds sRGB-encoded bytes in RGBA order: copied as they are, they are
    // what the output pass would write into these formats.
    switch (target.format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
        case VK_FORMAT_B8G8R8A8_UNORM:
        case VK_FORMAT_B8G8R8A8_SRGB:
            return true;
        default:
            return false;
    }
}

void Renderer::recordDeferredShading(VkCommandBuffer commands, const FrameSlot& slot,
                                     const FrameInput& input, const OutputTarget& target,
                                     bool fused) {
    // The visibility pass's writes, read by the compute pass.
    const vk::ImageBarrier visibility{visibility_.get(),
                                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    // The previous frame's output pass (and any readback copy) read the HDR image: wait for
    // those reads before the compute pass overwrites it.
    const vk::ImageBarrier hdr{
        hdr_.get(),
        VK_IMAGE_LAYOUT_UNDEFINED,
        VK_IMAGE_LAYOUT_GENERAL,
        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
        VK_ACCESS_2_NONE,
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    // An earlier fused frame's copy read the display image. Frames that do not write it
    // still bind it, and a bound storage image must be in its declared layout.
    vk::barrier(commands,
                {visibility,
                 hdr,
                 {display_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                  VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT}});

    const VkDescriptorSet sets[] = {slot.set, deferredSet_};
    // (The draw material's offset is unused here: the pass reads each pixel's material.)
    const std::uint32_t drawMaterialOffset = 0;
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, deferredPipelineLayout_, 0, 2,
                            sets, 1, &drawMaterialOffset);
    // As the forward path: the environment behind the scene in the final view only.
    const bool skybox = input.skybox && input.environmentLit && environment_.hasMap() &&
                        input.shading.view == View::Final;
    const gpu::OutputConstants output = outputConstants(input);
    const std::uint32_t displayOutput = fused ? 1u + output.toneMapper : 0u;
    Parts parts{};
    const std::size_t partCount = imageParts(input, parts);
    for (std::size_t p = 0; p < partCount; ++p) {
        const VkRect2D& rect = parts[p].scissor;
        vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE,
                          deferredPipeline(*parts[p].config, displayOutput));
        gpu::DeferredConstants constants{};
        constants.rect = {std::uint32_t(rect.offset.x), std::uint32_t(rect.offset.y),
                          rect.extent.width, rect.extent.height};
        constants.background = glm::vec4(input.background, 0.0f);
        constants.skybox = skybox ? 1u : 0u;
        // The output pass's constants (recordOutputPass), for the fused output.
        constants.dividerX = output.dividerX;
        constants.exposureScale = output.exposureScale;
        const bool blueFirst =
            target.format == VK_FORMAT_B8G8R8A8_UNORM || target.format == VK_FORMAT_B8G8R8A8_SRGB;
        constants.displayFlags = (blueFirst ? SL_DISPLAY_SWAP_RED_BLUE : 0u) |
                                 (precision_ == HdrPrecision::Float16 ? SL_DISPLAY_HALF_HDR : 0u);
        vkCmdPushConstants(commands, deferredPipelineLayout_,
                           VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(constants), &constants);
        vkCmdDispatch(commands, groupsFor(rect.extent.width), groupsFor(rect.extent.height), 1);
    }

    if (fused) {
        vk::barrier(commands,
                    {// The HDR image as the output pass leaves it (record()), for readback.
                     {hdr_.get(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
                     // The display values, copied into the target.
                     {display_.get(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT}});
        return;
    }
    vk::barrier(commands,
                {// The compute pass's writes, then blended over (and read by the output pass).
                 {hdr_.get(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                 // The visibility pass's depth, tested by the forward overlay.
                 {depth_.get(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                  VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                      VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                      VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, VK_IMAGE_ASPECT_DEPTH_BIT}});
}

void Renderer::recordGbufferPass(VkCommandBuffer commands, const FrameSlot& slot) {
    constexpr VkPipelineStageFlags2 kDepthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    // The previous frame's shading draw read the G-buffer; old contents are discarded.
    const auto toAttachment = [](const vk::Image& image) {
        return vk::ImageBarrier{image.get(),
                                VK_IMAGE_LAYOUT_UNDEFINED,
                                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                VK_ACCESS_2_NONE,
                                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
    };
    vk::barrier(commands,
                {toAttachment(gbuffer_[0]),
                 toAttachment(gbuffer_[1]),
                 toAttachment(gbuffer_[2]),
                 // The previous frame's depth tests and writes must finish before this
                 // frame clears it.
                 {depth_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                  kDepthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kDepthStages,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  VK_IMAGE_ASPECT_DEPTH_BIT}});
    std::array<VkRenderingAttachmentInfo, 3> colors{};
    for (std::size_t i = 0; i < colors.size(); ++i) {
        // Pixels without geometry keep the clear value, which the shading draw never reads.
        colors[i] = vk::colorAttachment(gbuffer_[i].view, VK_ATTACHMENT_LOAD_OP_CLEAR,
                                        VK_ATTACHMENT_STORE_OP_STORE);
    }
    // The shading draw tests against the depth: always stored.
    beginScenePass(commands, slot, colors, VK_ATTACHMENT_LOAD_OP_CLEAR,
                   VK_ATTACHMENT_STORE_OP_STORE);
    const VkRect2D everything{{0, 0}, hdr_.extent};
    vkCmdSetScissor(commands, 0, 1, &everything);
    // As the visibility pass: one pass for both parts of a split view, opaque and
    // alpha-masked draws only. The light markers are drawn forward after the shading.
    recordDraws(commands, slot.set, nullptr, false, 0, opaqueDrawCount_);
    vkCmdEndRendering(commands);
}

void Renderer::recordDeferredFragmentShading(VkCommandBuffer commands, const FrameSlot& slot,
                                             const FrameInput& input) {
    constexpr VkPipelineStageFlags2 kDepthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    // The G-buffer pass's writes, read by the fragment stage.
    const auto toSampled = [](const vk::Image& image) {
        return vk::ImageBarrier{image.get(),
                                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    };
    vk::barrier(
        commands,
        {toSampled(gbuffer_[0]),
         toSampled(gbuffer_[1]),
         toSampled(gbuffer_[2]),
         // The previous frame's output pass (and any readback copy) read the HDR image: those
         // reads end before the clear overwrites it. Old contents are discarded.
         {hdr_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
         // The G-buffer pass's depth, which the draw tests against (and stores again for the
         // forward overlay).
         {depth_.get(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
          VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kDepthStages,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kDepthStages,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
          VK_IMAGE_ASPECT_DEPTH_BIT}});

    // As the forward path: the clear colour (alpha 0: no geometry) and the skybox where
    // nothing is drawn, in the final view only.
    VkRenderingAttachmentInfo color =
        vk::colorAttachment(hdr_.view, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
    color.clearValue.color = {{input.background.r, input.background.g, input.background.b, 0.0f}};
    beginScenePass(commands, slot, color, VK_ATTACHMENT_LOAD_OP_LOAD,
                   needsForwardOverlay(input) ? VK_ATTACHMENT_STORE_OP_STORE
                                              : VK_ATTACHMENT_STORE_OP_DONT_CARE);
    const VkRect2D everything{{0, 0}, hdr_.extent};
    if (input.skybox && input.environmentLit && environment_.hasMap() &&
        input.shading.view == View::Final) {
        vkCmdSetScissor(commands, 0, 1, &everything);
        vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, skyboxPipeline_);
        vkCmdDraw(commands, 3, 1, 0, 0);
    }
    // Every fragment of the fullscreen triangle at depth 1 (see deferredFragmentPipeline()).
    const VkViewport farPlane{0.0f, 0.0f, float(hdr_.extent.width), float(hdr_.extent.height),
                              1.0f, 1.0f};
    vkCmdSetViewport(commands, 0, 1, &farPlane);
    const VkDescriptorSet sets[] = {slot.set, deferredSet_};
    const std::uint32_t drawMaterialOffset = 0;  // (unused: each pixel reads its own material)
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, deferredPipelineLayout_, 0,
                            2, sets, 1, &drawMaterialOffset);
    Parts parts{};
    const std::size_t partCount = imageParts(input, parts);
    for (std::size_t p = 0; p < partCount; ++p) {
        const VkRect2D& rect = parts[p].scissor;
        vkCmdSetScissor(commands, 0, 1, &rect);
        vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS,
                          deferredFragmentPipeline(*parts[p].config));
        gpu::DeferredConstants constants{};
        constants.rect = {std::uint32_t(rect.offset.x), std::uint32_t(rect.offset.y),
                          rect.extent.width, rect.extent.height};
        constants.background = glm::vec4(input.background, 0.0f);
        constants.displayFlags = precision_ == HdrPrecision::Float16 ? SL_DISPLAY_HALF_HDR : 0u;
        vkCmdPushConstants(commands, deferredPipelineLayout_,
                           VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(constants), &constants);
        vkCmdDraw(commands, 3, 1, 0, 0);
    }
    vkCmdEndRendering(commands);
    if (needsForwardOverlay(input)) {
        vk::barrier(
            commands,
            {// The shaded image and the depth, drawn over and tested by the overlay.
             {hdr_.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
             {depth_.get(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
              VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kDepthStages,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kDepthStages,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
              VK_IMAGE_ASPECT_DEPTH_BIT}});
    }
}

void Renderer::recordDisplayCopy(VkCommandBuffer commands, const OutputTarget& target) {
    vk::barrier(commands,
                {// As the output pass: the target's previous use must be over; its old
                 // contents are discarded.
                 {target.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  target.previousUseStages, target.previousWrites(), VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT}});
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.extent = {target.extent.width, target.extent.height, 1};
    vkCmdCopyImage(commands, display_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    vk::barrier(commands,
                {// The target as the output pass leaves it: what follows draws over it
                 // (the viewer's panel), presents it or copies it out, after the stage of
                 // the output pass's writes.
                 {target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT}});
}

void Renderer::recordForwardOverlay(VkCommandBuffer commands, const FrameSlot& slot,
                                    const FrameInput& input) {
    if (!needsForwardOverlay(input)) {
        return;
    }
    beginScenePass(
        commands, slot,
        vk::colorAttachment(hdr_.view, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_STORE),
        VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    if (hasBlendedDraws()) {
        Parts parts{};
        const std::size_t partCount = imageParts(input, parts);
        for (std::size_t p = 0; p < partCount; ++p) {
            vkCmdSetScissor(commands, 0, 1, &parts[p].scissor);
            recordDraws(commands, slot.set, parts[p].config, true, opaqueDrawCount_,
                        drawOrder_.size());
        }
    }
    const VkRect2D everything{{0, 0}, hdr_.extent};
    vkCmdSetScissor(commands, 0, 1, &everything);
    if (markersInOverlay(input)) {
        recordLightMarkers(commands, lightMarkerPipeline_, input);
    }
    vkCmdEndRendering(commands);
}

}  // namespace shadelab
