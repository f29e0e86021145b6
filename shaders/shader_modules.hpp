#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

namespace shadelab::shaders {

enum class ShaderStage : std::uint8_t { Vertex, Fragment, Compute };

// The pipelines built from a shader module: when its source, or a file it includes, changes
// while the viewer runs, these are rebuilt.
enum PipelineUse : std::uint32_t {
    kBlinnPhongScenePipelines = 1u << 0,  // the blinn-phong model's scene pass, every view
    kPbrScenePipelines = 1u << 1,         // pbr and pbr-custom, every view and term choice
    kOutputPipeline = 1u << 2,            // clamps and encodes the HDR image into the target
    kLightMarkerPipeline = 1u << 3,       // a dot at each light
    kSkyboxPipeline = 1u << 4,            // the environment behind the scene
    // The compute pipelines that precompute the environment's split-sum tables
    // (EnvironmentResources); rebuilt, and the tables recomputed, on a change.
    kEnvironmentPipelines = 1u << 5,
    kVisibilityPipelines = 1u << 6,  // the deferred path's visibility pass
};

struct ShaderModuleInfo {
    std::string_view file;  // in shaders/; its extension names the stage, as for glslc
    ShaderStage stage;
    std::uint32_t pipelines;  // PipelineUse bits
    // A macro defined when compiling (as glslc -DNAME), or empty: a row per variant of a file.
    std::string_view define = {};
};

// A model's .frag compiled as the deferred path's compute shader (fragment_common.glsl), and
// its variant without texture lookups, for devices that cannot index the texture array with
// a per-pixel index (shaderSampledImageArrayNonUniformIndexing).
inline constexpr std::string_view kDeferred = "SL_DEFERRED";
inline constexpr std::string_view kDeferredUntextured = "SL_DEFERRED_UNTEXTURED";
// As the fragment shader of a fullscreen draw over a G-buffer (DeferredShading::Fragment,
// untextured scenes), and visibility.frag as the pass that writes that G-buffer.
inline constexpr std::string_view kDeferredFragment = "SL_DEFERRED_FRAGMENT";
inline constexpr std::string_view kGbufferPass = "SL_GBUFFER_PASS";
// The same two for a multisampled visibility image (MSAA).
inline constexpr std::string_view kDeferredMsaa = "SL_DEFERRED_MSAA";
inline constexpr std::string_view kDeferredMsaaUntextured = "SL_DEFERRED_MSAA_UNTEXTURED";

// The fragment shaders' variant that indexes the texture array with constants only, for
// devices without shaderSampledImageArrayDynamicIndexing (src/render/gpu_textures.hpp).
inline constexpr std::string_view kConstantTextureIndices = "SL_CONSTANT_TEXTURE_INDICES";

// light_marker.frag as the deferred path's visibility pass draws the markers: their IDs.
inline constexpr std::string_view kMarkerVisibility = "SL_MARKER_VISIBILITY";

// Every shader module, one row each. This table is the only list: the build reads the file
// names from it (shaders/CMakeLists.txt and premake5.lua match the rows by the pattern
// `{"FILE", ShaderStage::`, one row per line), embeds the SPIR-V of each row in table order
// (embedded_shaders.cpp), and the run-time compiler of --shader-dir compiles the same files.
// A row may end with a macro name, `"NAME"}`, which both compilers define: the row is then a
// variant of FILE, embedded as FILE.NAME.spv.inc. A row's stage is its ShaderStage; where
// that is not the one FILE's extension names (a .frag compiled as a compute shader), the
// build passes it to glslc (-fshader-stage).
// Adding a shader is a row here plus the pipeline that uses it, found by shaderId("FILE").
// clang-format off
inline constexpr std::array kShaderModules = {
    ShaderModuleInfo{"BlinnPhong.vert", ShaderStage::Vertex, kBlinnPhongScenePipelines},
    ShaderModuleInfo{"BlinnPhong.frag", ShaderStage::Fragment, kBlinnPhongScenePipelines},
    ShaderModuleInfo{"BlinnPhong.frag", ShaderStage::Fragment, kBlinnPhongScenePipelines, "SL_CONSTANT_TEXTURE_INDICES"},
    ShaderModuleInfo{"BlinnPhong.frag", ShaderStage::Compute, kBlinnPhongScenePipelines, "SL_DEFERRED"},
    ShaderModuleInfo{"BlinnPhong.frag", ShaderStage::Compute, kBlinnPhongScenePipelines, "SL_DEFERRED_UNTEXTURED"},
    ShaderModuleInfo{"BlinnPhong.frag", ShaderStage::Fragment, kBlinnPhongScenePipelines, "SL_DEFERRED_FRAGMENT"},
    ShaderModuleInfo{"BlinnPhong.frag", ShaderStage::Compute, kBlinnPhongScenePipelines, "SL_DEFERRED_MSAA"},
    ShaderModuleInfo{"BlinnPhong.frag", ShaderStage::Compute, kBlinnPhongScenePipelines, "SL_DEFERRED_MSAA_UNTEXTURED"},
    ShaderModuleInfo{"PBR.vert", ShaderStage::Vertex, kPbrScenePipelines},
    ShaderModuleInfo{"PBR.frag", ShaderStage::Fragment, kPbrScenePipelines},
    ShaderModuleInfo{"PBR.frag", ShaderStage::Fragment, kPbrScenePipelines, "SL_CONSTANT_TEXTURE_INDICES"},
    ShaderModuleInfo{"PBR.frag", ShaderStage::Compute, kPbrScenePipelines, "SL_DEFERRED"},
    ShaderModuleInfo{"PBR.frag", ShaderStage::Compute, kPbrScenePipelines, "SL_DEFERRED_UNTEXTURED"},
    ShaderModuleInfo{"PBR.frag", ShaderStage::Fragment, kPbrScenePipelines, "SL_DEFERRED_FRAGMENT"},
    ShaderModuleInfo{"PBR.frag", ShaderStage::Compute, kPbrScenePipelines, "SL_DEFERRED_MSAA"},
    ShaderModuleInfo{"PBR.frag", ShaderStage::Compute, kPbrScenePipelines, "SL_DEFERRED_MSAA_UNTEXTURED"},
    ShaderModuleInfo{"fullscreen.vert", ShaderStage::Vertex, kOutputPipeline | kSkyboxPipeline | kBlinnPhongScenePipelines | kPbrScenePipelines},
    ShaderModuleInfo{"output.frag", ShaderStage::Fragment, kOutputPipeline},
    ShaderModuleInfo{"light_marker.vert", ShaderStage::Vertex, kLightMarkerPipeline},
    ShaderModuleInfo{"light_marker.frag", ShaderStage::Fragment, kLightMarkerPipeline},
    ShaderModuleInfo{"light_marker.frag", ShaderStage::Fragment, kLightMarkerPipeline, "SL_MARKER_VISIBILITY"},
    ShaderModuleInfo{"skybox.frag", ShaderStage::Fragment, kSkyboxPipeline},
    ShaderModuleInfo{"visibility.vert", ShaderStage::Vertex, kVisibilityPipelines},
    ShaderModuleInfo{"visibility.frag", ShaderStage::Fragment, kVisibilityPipelines},
    ShaderModuleInfo{"visibility.frag", ShaderStage::Fragment, kVisibilityPipelines, "SL_CONSTANT_TEXTURE_INDICES"},
    ShaderModuleInfo{"visibility.frag", ShaderStage::Fragment, kVisibilityPipelines, "SL_GBUFFER_PASS"},
    ShaderModuleInfo{"environment_prefilter.comp", ShaderStage::Compute, kEnvironmentPipelines},
    ShaderModuleInfo{"environment_irradiance.comp", ShaderStage::Compute, kEnvironmentPipelines},
    ShaderModuleInfo{"albedo_lut.comp", ShaderStage::Compute, kEnvironmentPipelines},
};
// clang-format on

inline constexpr std::size_t kShaderModuleCount = kShaderModules.size();

// A row of kShaderModules.
struct ShaderId {
    std::uint32_t index = 0;
    const ShaderModuleInfo& info() const { return kShaderModules[index]; }
    friend bool operator==(ShaderId, ShaderId) = default;
};

// The row of `file` compiled with `define` (none by default); a row missing from the table
// does not compile.
consteval ShaderId shaderId(std::string_view file, std::string_view define = {}) {
    for (std::uint32_t i = 0; i < kShaderModuleCount; ++i) {
        if (kShaderModules[i].file == file && kShaderModules[i].define == define) {
            return {i};
        }
    }
    throw std::logic_error("not a row of kShaderModules");
}

}  // namespace shadelab::shaders
