#pragma once

#include <array>
#include <map>

#include "render/shader_compiler.hpp"
#include "scene/environment.hpp"
#include "shading/registry.hpp"
#include "shared/gpu_types.h"
#include "vk/handles.hpp"
#include "vk/memory.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// GPU side of image-based lighting: the environment map with its mip chain, the irradiance
// map, one prefiltered-radiance mip chain per NDF and the directional-albedo tables. Every
// image is allocated once, at full size, and its descriptors never change; what an
// environment or a term choice needs is computed (compute shaders, submitted and waited for)
// the first time it is needed and kept until the environment changes. The tables do not
// depend on the environment and are kept for the renderer's lifetime.
class EnvironmentResources {
  public:
    // `code`: the SPIR-V of every shader module; the compute rows of kShaderModules are used.
    EnvironmentResources(const vk::Context& context, const ShaderCode& code);
    EnvironmentResources(const EnvironmentResources&) = delete;
    EnvironmentResources& operator=(const EnvironmentResources&) = delete;

    // Uploads `map` and computes its irradiance; the prefiltered maps are recomputed on next
    // use. The caller makes sure no frame in flight reads the images (waits for the device).
    // Throws UserError if the device cannot filter float images.
    void setMap(const EnvironmentMap& map);
    bool hasMap() const { return hasMap_; }

    // Replaces the compute shaders among `replacements` (edited sources, compiled again) and
    // recomputes what they computed: the irradiance map at once, the prefiltered maps and
    // the tables on next use. Waits for the device: frames in flight read the images.
    void replaceShaders(
        const std::vector<std::pair<shaders::ShaderId, std::vector<std::uint32_t>>>& replacements);

    // Computes what shading with `config` reads, if missing; returns the milliseconds spent.
    // With `environmentLit` (and a map), the NDF's prefiltered maps and the table; without,
    // the table only, and only where multiple-scattering compensation reads it.
    double prepare(const ShadingConfig& config, bool environmentLit);
    // The two parts of prepare(), for benchmarks: one NDF's prefiltered chain, one table.
    double prefilter(Ndf ndf);
    double computeAlbedoTable(ShadingModel model, const PbrTerms& terms);
    double lastUploadMilliseconds() const { return uploadMs_; }

    VkDescriptorImageInfo environmentImage() const;
    VkDescriptorImageInfo irradianceImage() const;
    VkDescriptorImageInfo prefilteredImage(std::uint32_t ndf) const;
    VkDescriptorImageInfo albedoTableImage() const;

  private:
    void createPrecomputeLayout();
    void clearAll();
    void computeIrradiance(VkCommandBuffer commands);
    vk::Unique<VkShaderModule>& moduleOf(shaders::ShaderId id);
    VkPipeline computePipeline(VkShaderModule module, std::vector<std::uint32_t> constants,
                               const char* name);
    VkDescriptorSet allocateSet(VkImageView output, const char* name);

    const vk::Context& context_;
    bool canFilterFloat_ = false;
    bool hasMap_ = false;
    double uploadMs_ = 0.0;
    std::array<bool, SL_NDF_COUNT> prefiltered_{};
    std::array<bool, SL_ALBEDO_LUT_LAYERS> tableReady_{};

    vk::Unique<VkSampler> environmentSampler_;  // linear, mipmapped, wraps in u
    vk::Unique<VkSampler> tableSampler_;        // linear, clamped
    vk::Image environment_;                     // kEnvironmentWidth x kEnvironmentHeight, mips
    vk::Image irradiance_;
    std::array<vk::Image, SL_NDF_COUNT> prefilteredMaps_;
    std::array<std::array<vk::Unique<VkImageView>, SL_PREFILTER_LEVELS>, SL_NDF_COUNT> levelViews_;
    vk::Image albedoTables_;

    vk::Unique<VkDescriptorSetLayout> precomputeSetLayout_;
    vk::Unique<VkPipelineLayout> precomputeLayout_;
    vk::Unique<VkDescriptorPool> precomputePool_;
    VkDescriptorSet irradianceSet_ = VK_NULL_HANDLE;
    std::array<std::array<VkDescriptorSet, SL_PREFILTER_LEVELS>, SL_NDF_COUNT> prefilterSets_{};
    VkDescriptorSet tableSet_ = VK_NULL_HANDLE;
    vk::Unique<VkShaderModule> prefilterShader_;
    vk::Unique<VkShaderModule> irradianceShader_;
    vk::Unique<VkShaderModule> tableShader_;
    std::map<std::vector<std::uint32_t>, vk::Unique<VkPipeline>> pipelines_;  // by module+constants
};

// The directional-albedo table layer a configuration reads.
std::uint32_t albedoTableLayer(ShadingModel model, const PbrTerms& terms);

}  // namespace shadelab
