// Resources of the scene pass, shared by every scene shader.
#ifndef SCENE_INTERFACE_GLSL
#define SCENE_INTERFACE_GLSL

#include "generated/shading_vocabulary.glsl"
#include "shared/gpu_types.h"

layout(set = 0, binding = SL_BINDING_FRAME, std140) uniform FrameBlock {
    FrameUniforms frame;
};

// Uniform, as every invocation reads the same light at a time (a 32 KiB block: the device
// check asks for that range).
layout(set = 0, binding = SL_BINDING_LIGHTS, std140) uniform LightBlock {
    GpuLight lights[SL_MAX_LIGHTS];
};

layout(set = 0, binding = SL_BINDING_MATERIALS, std430) readonly buffer MaterialBlock {
    GpuMaterial materials[];
};

#ifndef SL_DEFERRED
// The draw's material, the same bytes as materials[draw.materialIndex] (the renderer binds this
// block at that element): what the fragment stage reads of it are uniform loads, which
// devices serve from their constant caches; CPU devices (lavapipe) load a storage buffer lane
// by lane in each SIMD group.
layout(set = 0, binding = SL_BINDING_DRAW_MATERIAL, std140) uniform DrawMaterialBlock {
    GpuMaterial drawMaterial;
};
#endif

// The scene's textures: one array of combined image samplers of a fixed per-device size,
// indexed through the material (a per-draw, dynamically uniform index). Elements the scene
// does not use repeat element 0, so every element is valid.
#ifdef SL_CONSTANT_TEXTURE_INDICES
// Devices that cannot index sampler arrays dynamically: the draw's material's own textures,
// one element per slot (absent maps repeat a placeholder), indexed only by constants.
layout(set = SL_SET_MATERIAL, binding = SL_BINDING_MATERIAL_TEXTURES) uniform sampler2D
    slotTextures[SL_SLOT_COUNT];
#else
layout(constant_id = SL_SPEC_TEXTURE_CAPACITY) const uint kTextureCapacity = 1u;
layout(set = 0, binding = SL_BINDING_TEXTURES) uniform sampler2D textures[kTextureCapacity];
#endif

#ifndef SL_DEFERRED
// (The deferred pass has push constants of its own and sets `draw` per pixel.)
layout(push_constant) uniform DrawBlock {
    DrawConstants draw;
};
#endif

layout(constant_id = SL_SPEC_VIEW) const uint kView = SL_VIEW_FINAL;
// The texture slots the pipeline's materials use (SL_SPEC_TEXTURE_SLOTS); all by default.
layout(constant_id = SL_SPEC_TEXTURE_SLOTS) const uint kTextureSlots = 0xffu;

#endif
