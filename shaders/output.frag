#version 460
// Output pass: turns the linear HDR scene image into what is displayed (display_mapping.glsl),
// sRGB-encoded by the hardware when the target format is *_SRGB, else here. The window and the
// headless PNG both come from this mapping; the PFM is the scene image itself, before
// exposure.
#include "display_mapping.glsl"

layout(set = 0, binding = SL_BINDING_HDR_IMAGE) uniform sampler2D hdrImage;
layout(constant_id = SL_SPEC_ENCODE_SRGB) const uint kEncodeSrgb = 0u;
layout(constant_id = SL_SPEC_TONE_MAPPER) const uint kToneMapper = SL_TONEMAP_CLAMP;
layout(push_constant) uniform OutputBlock {
    OutputConstants constants;
};

layout(location = 0) out vec4 outColor;

void main() {
    vec3 linear = texelFetch(hdrImage, ivec2(gl_FragCoord.xy), 0).rgb;
    vec3 display = displayValue(linear, int(gl_FragCoord.x), constants, kToneMapper);
    outColor = vec4(kEncodeSrgb != 0u ? encodeSrgb(display) : display, 1.0);
}
