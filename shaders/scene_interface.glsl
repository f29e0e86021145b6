// Resources of the scene pass, shared by every scene shader.
#ifndef SCENE_INTERFACE_GLSL
#define SCENE_INTERFACE_GLSL

#include "generated/shading_vocabulary.glsl"
#include "shared/gpu_types.h"

layout(set = 0, binding = SL_BINDING_FRAME, std140) uniform FrameBlock {
    FrameUniforms frame;
};

layout(set = 0, binding = SL_BINDING_LIGHTS, std430) readonly buffer LightBlock {
    GpuLight lights[];
};

layout(set = 0, binding = SL_BINDING_MATERIALS, std430) readonly buffer MaterialBlock {
    GpuMaterial materials[];
};

layout(push_constant) uniform DrawBlock {
    DrawConstants draw;
};

layout(constant_id = SL_SPEC_VIEW) const uint kView = SL_VIEW_FINAL;

#endif
