// The vertex stage of every shading model: models are defined in world space (no
// model matrix), so the vertex attributes pass through unchanged for per-fragment shading.
#include "scene_interface.glsl"

layout(location = SL_ATTRIBUTE_POSITION) in vec3 inPosition;
layout(location = SL_ATTRIBUTE_NORMAL) in vec3 inNormal;
layout(location = SL_ATTRIBUTE_UV) in vec2 inUv;
layout(location = SL_ATTRIBUTE_TANGENT) in vec4 inTangent;
layout(location = SL_ATTRIBUTE_COLOR) in vec4 inColor;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outTangent;
layout(location = 4) out vec4 outColor;

void main() {
    outWorldPosition = inPosition;
    outWorldNormal = inNormal;
    outUv = inUv;
    outTangent = inTangent;
    outColor = inColor;
    gl_Position = frame.viewProjection * vec4(inPosition, 1.0);
}
