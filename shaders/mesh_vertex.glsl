// The vertex stage of every shading model: models are defined in world space (no
// model matrix), so position and normal pass through unchanged for per-fragment shading.
#include "scene_interface.glsl"

layout(location = SL_ATTRIBUTE_POSITION) in vec3 inPosition;
layout(location = SL_ATTRIBUTE_NORMAL) in vec3 inNormal;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;

void main() {
    outWorldPosition = inPosition;
    outWorldNormal = inNormal;
    gl_Position = frame.viewProjection * vec4(inPosition, 1.0);
}
