#pragma once

#include <array>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <tuple>

#include "render/environment_resources.hpp"
#include "render/frame_input.hpp"
#include "render/gpu_scene.hpp"
#include "render/gpu_timer.hpp"
#include "render/scene_descriptors.hpp"
#include "render/shader_compiler.hpp"
#include "shared/gpu_types.h"
#include "vk/handles.hpp"
#include "vk/memory.hpp"

namespace shadelab {

namespace vk {
class Context;
}
struct ReadbackSource;

inline constexpr std::uint32_t kFramesInFlight = 2;

// The image the output pass writes: a swapchain image, or the headless colour image.
struct OutputTarget {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkExtent2D extent{};
    // Stages of the image's previous use that the output pass must wait for: the
    // swapchain's acquire-semaphore wait stage, or the headless readback copy.
    VkPipelineStageFlags2 previousUseStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    // The image's format, and whether it may be a copy's destination: then the deferred path
    // can write the display values itself and copy them in (Renderer::canFuseOutput).
    VkFormat format = VK_FORMAT_UNDEFINED;
    bool copyDestination = false;

    // The writes of an earlier frame into the image within previousUseStages (its output pass
    // or display copy), which a new frame's writes must follow: a memory dependency, not
    // only an execution one, or the older writes could land after the newer.
    VkAccessFlags2 previousWrites() const {
        VkAccessFlags2 access = VK_ACCESS_2_NONE;
        if (previousUseStages & VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT) {
            access |= VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
        }
        if (previousUseStages & VK_PIPELINE_STAGE_2_COPY_BIT) {
            access |= VK_ACCESS_2_TRANSFER_WRITE_BIT;
        }
        return access;
    }
};

// Records a frame: the scene pass renders linear radiance (or a debug view) into an HDR
// float image (with MSAA: into a multisampled target resolved into it), then the output pass
// exposes, tone maps and encodes it into the target. Shared by the window and
// headless paths, which differ only in what the target image is and what happens after.
class Renderer {
  public:
    static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
    // The deferred path's visibility image: float(triangle + 1) per sample, or a light
    // marker's ID (SL_MARKER_ID), exact below 2^24; scenes of kMaxDeferredTriangles or more
    // triangles, whose IDs would reach the markers', render forward.
    static constexpr VkFormat kVisibilityFormat = VK_FORMAT_R32_SFLOAT;
    // The G-buffer's: the interpolated inputs exactly as the fragment stage has them.
    static constexpr VkFormat kGbufferFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    static constexpr std::uint64_t kMaxDeferredTriangles = SL_MARKER_ID_BASE;

    // `code`: the SPIR-V of every shader module (embedded, or compiled from --shader-dir).
    // `samples`: MSAA samples per pixel of the scene pass; throws UserError if the device
    // does not support the count (render/msaa.hpp).
    Renderer(const vk::Context& context, const Scene& scene, VkFormat outputFormat,
             HdrPrecision precision = HdrPrecision::Float32,
             const ShaderCode& code = embeddedShaderCode(), std::uint32_t samples = 1);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Records both passes into `commands` for frame slot `slot` (< kFramesInFlight). The
    // caller has waited for that slot's previous frame. After this the HDR image is in
    // SHADER_READ_ONLY_OPTIMAL and the target in COLOR_ATTACHMENT_OPTIMAL, ready for the
    // stages of the output pass's writes (COLOR_ATTACHMENT_OUTPUT) and reads (FRAGMENT_SHADER)
    // to be waited for.
    void record(VkCommandBuffer commands, std::uint32_t slot, const FrameInput& input,
                const OutputTarget& target);

    // Replaces the given shader modules (edited sources, compiled again) between frames and
    // rebuilds the pipelines built from them (kShaderModules says which). Frames in flight
    // keep their old pipelines, which are destroyed once record() has been called for every
    // frame slot, that is, once the caller has waited for every frame that could use them.
    void replaceShaders(
        const std::vector<std::pair<shaders::ShaderId, std::vector<std::uint32_t>>>& replacements);

    // Replaces the scene's buffers (a model loaded at runtime). Waits for the device: frames
    // in flight still read the old buffers.
    void setScene(const Scene& scene);

    // Sets the environment that lights frames whose input asks for it. Waits for the device.
    void setEnvironment(const EnvironmentMap& map);
    EnvironmentResources& environment() { return environment_; }

    // GPU times of the frame last recorded in `slot`; call after waiting for its fence.
    std::optional<GpuFrameTimes> collectGpuTimes(std::uint32_t slot) {
        return timer_.collect(slot);
    }
    double uploadMilliseconds() const { return uploadMs_; }

    // Changes the MSAA sample count (throws UserError if unsupported, keeping the current
    // one). Waits for the device, then the scene-pass pipelines and targets are recreated.
    void setSampleCount(std::uint32_t samples);
    std::uint32_t sampleCount() const { return std::uint32_t(samples_); }

    // The HDR image as a readback source (see frame_capture.hpp), after record(): the
    // output pass has sampled it.
    ReadbackSource hdrReadbackSource() const;

    // Why the deferred path cannot render the current scene with the current sample count on
    // this device (empty: it can). A frame that asks for it then renders forward.
    // (A literal: frames ask every time, and allocate nothing.)
    std::string_view deferredUnavailableReason() const;
    // The path a frame asking for `requested` renders with.
    RenderPath resolvePath(RenderPath requested, std::size_t lightCount) const;
    // Throws UserError if `requested` is Deferred and deferredUnavailableReason() is not empty.
    void requirePath(RenderPath requested) const;
    // Frames (of every renderer) that asked for the deferred path and rendered forward.
    static std::uint64_t deferredFallbacks();
    // The path of the frame last recorded.
    RenderPath lastPath() const { return lastPath_; }
    // Whether the frame last recorded had its output pass fused into the deferred compute
    // pass (README, "Render paths"), its display values copied into the target.
    bool lastOutputFused() const { return lastOutputFused_; }
    // Where the deferred frame last recorded shaded its pixels (Compute or Fragment).
    DeferredShading lastDeferredShading() const { return lastDeferredShading_; }

    VkExtent2D extent() const { return hdr_.extent; }
    HdrPrecision hdrPrecision() const { return precision_; }
    const GpuScene& gpuScene() const { return scene_; }

  private:
    struct FrameSlot {
        vk::Buffer uniforms;  // FrameUniforms
        vk::Buffer lights;    // GpuLight[SL_MAX_LIGHTS]
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    // The last members: the sample count, and blended (alpha BLEND materials) or not. The
    // cull mode is dynamic state (double-sided materials), so it needs no key.
    // Model, view, terms (with multiscatter), samples, blended, texture slots, environment.
    using PipelineKey = std::tuple<ShadingModel, View, Ndf, Masking, DiffuseTerm, bool,
                                   VkSampleCountFlagBits, bool, std::uint32_t, bool>;

    // A part of the image shaded with one configuration: the whole image, or one side of a
    // split view.
    struct Part {
        const ShadingConfig* config;
        VkRect2D scissor;
    };
    using Parts = std::array<Part, 2>;
    std::size_t imageParts(const FrameInput& input, Parts& parts) const;

    void sortDraws(const glm::vec3& camera);
    void chooseCullModes(const FrameInput& input);
    // Draws drawOrder_[begin, end) with the scene pipelines of `config` (blended or not), or
    // with the visibility pipelines where `config` is null. `sceneSet` is the frame's set 0,
    // bound again at each draw's material.
    void recordDraws(VkCommandBuffer commands, VkDescriptorSet sceneSet,
                     const ShadingConfig* config, bool blended, std::size_t begin, std::size_t end);
    SceneSetResources sceneResources(const FrameSlot& slot) const;
    void createLayouts();
    void createFrameSlots();
    void ensureTargets(VkExtent2D extent);
    void createLightMarkerPipeline();
    void createSkyboxPipeline();
    VkPipeline scenePipeline(const ShadingConfig& config, bool blended, std::uint32_t textureSlots);
    shaders::ShaderId sceneFragmentShader(ShadingModel model) const;
    // The model's deferred shading shader: the compute one, or with `fragment` the fullscreen
    // draw's fragment shader.
    shaders::ShaderId deferredShader(ShadingModel model, bool fragment) const;
    shaders::ShaderId visibilityShader() const;
    // The scene shaders' specialization constants, by SL_SPEC_* id.
    std::vector<std::uint32_t> shadingConstants(View view, const PbrTerms& terms,
                                                std::uint32_t textureSlots) const;
    void createOutputPipelines();
    // The deferred path (renderer_deferred.cpp).
    void createDeferredLayouts();
    void countFallback(RenderPath requested) const;
    void writeDeferredSet();
    // The visibility pass's pipeline, or the G-buffer pass's (lastDeferredShading_ Fragment).
    VkPipeline visibilityPipeline(std::uint32_t textureSlots, bool alphaTest);
    // `displayOutput`: SL_SPEC_DISPLAY_OUTPUT (0, or 1 + the fused output's tone mapper).
    VkPipeline deferredPipeline(const ShadingConfig& config, std::uint32_t displayOutput);
    // The fullscreen draw that shades the deferred frame's covered pixels from the G-buffer.
    VkPipeline deferredFragmentPipeline(const ShadingConfig& config);
    // Where this deferred frame shades (DeferredShading): Fragment where asked for, or by Auto
    // on CPU devices, if the G-buffer holds what the frame needs (one sample a pixel, no
    // textures, at most SL_MAX_UNIFORM_MATERIALS materials, no view of uv or tangents).
    DeferredShading deferredShadingFor(const FrameInput& input) const;
    // Sets sceneTextureSlots_ and sceneHasBlendedDraws_ for the scene just uploaded.
    void summarizeScene();
    // What the forward path draws after the opaque draws: blended draws, light markers.
    bool hasBlendedDraws() const { return sceneHasBlendedDraws_; }
    static bool drawsLightMarkers(const FrameInput& input) {
        return input.lightMarkers && !input.lights.empty();
    }
    // Whether the deferred path draws this frame's light markers forward over the shaded
    // image: where the scene has blended draws, which the forward path draws before them. Else
    // its visibility pass draws them, and the compute pass colours them.
    bool markersInOverlay(const FrameInput& input) const {
        return drawsLightMarkers(input) &&
               (hasBlendedDraws() || lastDeferredShading_ == DeferredShading::Fragment);
    }
    // Whether the deferred path draws anything forward over the shaded image this frame.
    bool needsForwardOverlay(const FrameInput& input) const {
        return hasBlendedDraws() || markersInOverlay(input);
    }
    // Binds `pipeline` (the markers' colours or their visibility IDs) and draws a marker at
    // each of the frame's lights, over the whole image.
    void recordLightMarkers(VkCommandBuffer commands, VkPipeline pipeline,
                            const FrameInput& input) const;
    // Whether this deferred frame can write the display image in its compute pass instead of
    // running the output pass: nothing is drawn forward over it, and the target takes a copy
    // of an 8-bit RGBA or BGRA image.
    bool canFuseOutput(const FrameInput& input, const OutputTarget& target) const;
    void recordVisibilityPass(VkCommandBuffer commands, const FrameSlot& slot,
                              const FrameInput& input);
    // With `fused`, also writes the display image and copies it into `target`.
    void recordDeferredShading(VkCommandBuffer commands, const FrameSlot& slot,
                               const FrameInput& input, const OutputTarget& target, bool fused);
    // DeferredShading::Fragment: the G-buffer pass (the opaque draws' interpolated inputs),
    // then the shading as a fullscreen draw per part of the image.
    void recordGbufferPass(VkCommandBuffer commands, const FrameSlot& slot);
    // Whether the G-buffer holds what `config`'s view needs (no texture coordinate or tangent).
    static bool gbufferCanShade(const ShadingConfig& config);
    void recordDeferredFragmentShading(VkCommandBuffer commands, const FrameSlot& slot,
                                       const FrameInput& input);
    void recordDisplayCopy(VkCommandBuffer commands, const OutputTarget& target);
    void recordForwardOverlay(VkCommandBuffer commands, const FrameSlot& slot,
                              const FrameInput& input);
    void beginScenePass(VkCommandBuffer commands, const FrameSlot& slot,
                        const VkRenderingAttachmentInfo& color, VkAttachmentLoadOp depthLoad,
                        VkAttachmentStoreOp depthStore) const {
        beginScenePass(commands, slot, {&color, 1}, depthLoad, depthStore);
    }
    void beginScenePass(VkCommandBuffer commands, const FrameSlot& slot,
                        std::span<const VkRenderingAttachmentInfo> colors,
                        VkAttachmentLoadOp depthLoad, VkAttachmentStoreOp depthStore) const;
    void retire(vk::Unique<VkPipeline> pipeline);
    void releaseRetired(std::uint32_t slot);
    void writeFrameData(FrameSlot& slot, const FrameInput& input) const;
    void recordScenePass(VkCommandBuffer commands, const FrameSlot& slot, const FrameInput& input);
    void recordOutputPass(VkCommandBuffer commands, const OutputTarget& target,
                          const gpu::OutputConstants& output);
    int splitColumn(const FrameInput& input) const;
    // The display mapping of this frame (exposure, tone mapper, the split view's divider), as
    // the output pass and the fused output apply it.
    gpu::OutputConstants outputConstants(const FrameInput& input) const;

    const vk::Context& context_;
    VkFormat outputFormat_;
    HdrPrecision precision_;
    VkFormat hdrFormat_;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    double uploadMs_ = 0.0;
    TextureCapacity textureCapacity_;
    std::vector<SceneBinding> sceneBindings_;
    GpuScene scene_;
    GpuTimer timer_;
    EnvironmentResources environment_;
    vk::Unique<VkPipelineCache> pipelineCache_;
    vk::Unique<VkDescriptorSetLayout> sceneSetLayout_;
    // Set 1, only on devices without dynamic indexing of sampler arrays (TextureCapacity).
    vk::Unique<VkDescriptorSetLayout> materialSetLayout_;
    MaterialSets materialSets_;
    vk::Unique<VkPipelineLayout> scenePipelineLayout_;
    vk::Unique<VkDescriptorSetLayout> outputSetLayout_;
    vk::Unique<VkPipelineLayout> outputPipelineLayout_;
    vk::Unique<VkDescriptorPool> descriptorPool_;
    vk::Unique<VkSampler> hdrSampler_;
    // By kShaderModules row; null for the compute rows (EnvironmentResources has those).
    std::array<vk::Unique<VkShaderModule>, shaders::kShaderModuleCount> modules_;
    std::array<vk::Unique<VkPipeline>, 4> outputPipelines_;  // per ToneMapper (SL_TONEMAP_*)
    // The deferred path: its compute pass's set (the visibility and HDR images, the scene's
    // vertices and indices; rewritten on resize and scene change) and pipelines.
    vk::Unique<VkDescriptorSetLayout> deferredSetLayout_;
    vk::Unique<VkPipelineLayout> deferredPipelineLayout_;
    vk::Unique<VkDescriptorPool> deferredPool_;
    VkDescriptorSet deferredSet_ = VK_NULL_HANDLE;
    // By configuration, SL_SPEC_DISPLAY_OUTPUT and whether it is the fragment stage's.
    using DeferredPipelineKey = std::tuple<PipelineKey, std::uint32_t, bool>;
    std::map<DeferredPipelineKey, vk::Unique<VkPipeline>> deferredPipelines_;
    // By texture slots, alpha test and G-buffer pass or not.
    std::map<std::tuple<std::uint32_t, bool, bool>, vk::Unique<VkPipeline>> visibilityPipelines_;
    bool hdrStorage_ = false;  // the HDR format supports storage writes (the compute pass's)
    std::uint32_t sceneTextureSlots_ = 0;  // the union of the scene's materials' slots
    bool sceneHasBlendedDraws_ = false;    // some draw's material blends (AlphaMode::Blend)
    // The device can render and sample the visibility image with samples_ samples (set with
    // samples_; the visibility image, its marker pipeline and the deferred path need it).
    bool visibilitySamplesSupported_ = false;
    RenderPath lastPath_ = RenderPath::Forward;
    bool lastOutputFused_ = false;
    DeferredShading lastDeferredShading_ = DeferredShading::Compute;
    vk::Unique<VkPipeline> lightMarkerPipeline_;
    vk::Unique<VkPipeline> markerVisibilityPipeline_;  // empty where there is no visibility image
    vk::Unique<VkPipeline> skyboxPipeline_;
    std::map<PipelineKey, vk::Unique<VkPipeline>> scenePipelines_;
    // Whether this frame is lit by an environment (set by record(); selects the pipelines).
    bool environmentLit_ = false;
    // Pipelines replaced by replaceShaders(), kept while a frame in flight may use them.
    struct RetiredPipeline {
        vk::Unique<VkPipeline> pipeline;
        std::uint32_t slotsInFlight;  // bit s: slot s may still run a frame that uses it
    };
    std::vector<RetiredPipeline> retired_;
    std::vector<std::uint32_t> drawOrder_;  // this frame's order of scene_.draws
    std::vector<float> drawDistance_;
    std::vector<VkCullModeFlags> drawCullModes_;  // this frame's, of each of scene_.draws
    std::size_t opaqueDrawCount_ = 0;             // drawOrder_'s opaque and masked draws come first
    std::array<FrameSlot, kFramesInFlight> slots_;
    VkDescriptorSet outputSet_ = VK_NULL_HANDLE;
    vk::Image hdr_;         // single-sample: what the output pass and the readback read
    vk::Image msaaColor_;   // with MSAA: the multisampled colour target resolved into hdr_
    vk::Image depth_;       // as many samples as the colour target
    vk::Image visibility_;  // the deferred path's triangle + 1 per sample (kVisibilityFormat)
    // The G-buffer of the fragment-stage deferred shading (SL_BINDING_GBUFFER_*): position
    // and material, normal and flip, vertex colour; where the deferred path can run at 1x.
    std::array<vk::Image, 3> gbuffer_;
    vk::Image display_;  // the fused output's display values (R8G8B8A8_UNORM, sRGB-encoded)
    VkSampleCountFlagBits targetSamples_ = VK_SAMPLE_COUNT_1_BIT;  // of msaaColor_, depth_
};

}  // namespace shadelab
