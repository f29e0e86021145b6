#version 460
// The environment behind the scene: the radiance along each pixel's view ray. Alpha 0, like
// the clear colour, marks the pixel as having no geometry.
#include "environment.glsl"

layout(location = 0) out vec4 outColor;

void main() {
    // The scene pass flips Y with a negative viewport height: framebuffer row 0 is NDC y = 1.
    vec2 ndc = vec2(gl_FragCoord.x * frame.viewport.z * 2.0 - 1.0,
                    1.0 - gl_FragCoord.y * frame.viewport.w * 2.0);
    vec4 point = frame.inverseViewProjection * vec4(ndc, 0.5, 1.0);
    vec3 direction = normalize(point.xyz / point.w - frame.cameraPosition.xyz);
    outColor = vec4(environmentRadiance(direction), 0.0);
}
