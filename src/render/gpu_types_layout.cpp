// Compile-time proof that the C++ view of the shared GPU structs matches std140 (uniform
// blocks) and std430 (storage buffers). Every member is a vec4, uvec4 or mat4, whose
// std140/std430 alignment and size are 16 and 16/64 bytes, or one of four 4-byte scalars that
// fill such a slot; glm packs them the same way. tests/unit/test_gpu_layout.cpp compares the
// offsets glslc gave the GLSL side.
#include <cstddef>

#include "shading/tone_mapping.hpp"
#include "shared/gpu_types.h"

namespace shadelab::gpu {

static_assert(sizeof(vec4) == 16 && sizeof(uvec4) == 16 && sizeof(mat4) == 64);

static_assert(offsetof(FrameUniforms, viewProjection) == 0);
static_assert(offsetof(FrameUniforms, cameraPosition) == 64);
static_assert(offsetof(FrameUniforms, ambient) == 80);
static_assert(offsetof(FrameUniforms, lightCount) == 96);
static_assert(offsetof(FrameUniforms, reserved2) == 108);
static_assert(offsetof(FrameUniforms, viewport) == 112);
static_assert(offsetof(FrameUniforms, inverseViewProjection) == 128);
static_assert(offsetof(FrameUniforms, environment) == 192);
static_assert(sizeof(FrameUniforms) == 208);
static_assert(offsetof(PrecomputeConstants, roughness) == 16);
static_assert(offsetof(PrecomputeConstants, log2TexelSolidAngle) == 20);
static_assert(sizeof(PrecomputeConstants) == 32);

static_assert(offsetof(GpuLight, position) == 0);
static_assert(offsetof(GpuLight, color) == 16);
static_assert(sizeof(GpuLight) == 32);  // the array stride of the struct (std140 and std430)

static_assert(offsetof(GpuMaterial, diffuse) == 0);
static_assert(offsetof(GpuMaterial, specular) == 16);
static_assert(offsetof(GpuMaterial, emissive) == 32);
static_assert(offsetof(GpuMaterial, shininess) == 48);
static_assert(offsetof(GpuMaterial, metalness) == 52);
static_assert(offsetof(GpuMaterial, roughnessFactor) == 56);
static_assert(offsetof(GpuMaterial, normalScale) == 60);
static_assert(offsetof(GpuMaterial, occlusionStrength) == 64);
static_assert(offsetof(GpuMaterial, alphaCutoff) == 68);
static_assert(offsetof(GpuMaterial, alphaMode) == 72);
static_assert(offsetof(GpuMaterial, doubleSided) == 76);
static_assert(offsetof(GpuMaterial, slots) == 80);
static_assert(sizeof(GpuTextureSlot) == 48);
static_assert(offsetof(GpuTextureSlot, u) == 16);
static_assert(offsetof(GpuTextureSlot, v) == 32);
static_assert(offsetof(GpuMaterial, padding) == 80 + 48 * SL_SLOT_COUNT);
static_assert(sizeof(GpuMaterial) == SL_MATERIAL_STRIDE && SL_MATERIAL_STRIDE % 256 == 0);

static_assert(offsetof(DrawConstants, firstTriangle) == 4);
static_assert(sizeof(DrawConstants) == 8);
static_assert(offsetof(DeferredConstants, background) == 16);
static_assert(offsetof(DeferredConstants, skybox) == 32);
static_assert(offsetof(DeferredConstants, dividerX) == 36);
static_assert(offsetof(DeferredConstants, exposureScale) == 40);
static_assert(offsetof(DeferredConstants, displayFlags) == 44);
static_assert(sizeof(DeferredConstants) == 48);
static_assert(offsetof(OutputConstants, dividerX) == 0);
static_assert(offsetof(OutputConstants, toneMapper) == 4);
static_assert(offsetof(OutputConstants, exposureScale) == 8);
static_assert(sizeof(OutputConstants) == 12);
static_assert(std::uint32_t(ToneMapper::Clamp) == SL_TONEMAP_CLAMP);
static_assert(std::uint32_t(ToneMapper::Reinhard) == SL_TONEMAP_REINHARD);
static_assert(std::uint32_t(ToneMapper::Aces) == SL_TONEMAP_ACES);
static_assert(std::uint32_t(ToneMapper::PbrNeutral) == SL_TONEMAP_PBR_NEUTRAL);

}  // namespace shadelab::gpu
