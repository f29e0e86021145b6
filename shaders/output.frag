#version 460
// Output pass: turns the linear HDR scene image into what is displayed. Values are clamped
// to [0, 1] and sRGB-encoded, by the hardware when the target format is *_SRGB, else here.
// The window and the headless PNG both come from this shader, so they are identical.
#include "shared/gpu_types.h"

layout(set = 0, binding = SL_BINDING_HDR_IMAGE) uniform sampler2D hdrImage;
layout(constant_id = SL_SPEC_ENCODE_SRGB) const uint kEncodeSrgb = 0u;
layout(push_constant) uniform OutputBlock {
    OutputConstants constants;
};

layout(location = 0) out vec4 outColor;

vec3 encodeSrgb(vec3 linear) {
    vec3 low = linear * 12.92;
    vec3 high = 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(linear, vec3(0.0031308)));
}

void main() {
    vec3 linear = texelFetch(hdrImage, ivec2(gl_FragCoord.xy), 0).rgb;
    // NaN compares false everywhere; map it to 0 so it cannot reach the display.
    linear = clamp(mix(linear, vec3(0.0), isnan(linear)), 0.0, 1.0);
    // The split view's divider: two pixel columns, drawn on the display only (the linear
    // image stays the two halves' radiance).
    int x = int(gl_FragCoord.x);
    if (constants.dividerX >= 0 && (x == constants.dividerX || x == constants.dividerX - 1)) {
        linear = vec3(1.0);
    }
    outColor = vec4(kEncodeSrgb != 0u ? encodeSrgb(linear) : linear, 1.0);
}
