#version 460
// A dot at each active light (one instance per light), so lights can be seen and told apart:
// a camera-facing square of fixed size in pixels, turned into a disc by the fragment shader.
#include "scene_interface.glsl"
#include "light_marker.glsl"

layout(location = 0) out vec2 outCorner;
layout(location = 1) flat out vec3 outColor;
layout(location = 2) flat out uint outLight;

const float kRadiusPixels = 5.0;
const vec2 kCorners[6] =
    vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
    GpuLight light = lights[gl_InstanceIndex];
    vec2 corner = kCorners[gl_VertexIndex];
    vec4 clip = frame.viewProjection * vec4(light.position.xyz, 1.0);
    // An offset of d pixels is 2 d / size in normalized device coordinates, times w in clip space.
    clip.xy += corner * kRadiusPixels * 2.0 * frame.viewport.zw * clip.w;
    gl_Position = clip;
    outCorner = corner;
    outColor = markerHue(light.color.rgb);
    outLight = uint(gl_InstanceIndex);
}
