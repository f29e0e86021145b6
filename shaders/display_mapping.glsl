// What the display shows of a linear radiance (README, "Tone mapping and exposure"): scaled by
// the exposure 2^EV, tone mapped, clamped to [0, 1], with the split view's divider. The output
// pass (output.frag) applies it to the HDR scene image; the deferred path's compute pass
// applies it to each pixel it shades when it writes the display image itself (README, "Render
// paths"). src/shading/tone_mapping.cpp is the CPU counterpart the tests compare against.
#ifndef DISPLAY_MAPPING_GLSL
#define DISPLAY_MAPPING_GLSL

#include "shared/gpu_types.h"

// The largest half float: above it the rational operators would overflow to inf / inf.
const float kMaxDisplayInput = 65504.0;

vec3 encodeSrgb(vec3 linear) {
    vec3 low = linear * 12.92;
    vec3 high = 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThanEqual(linear, vec3(0.0031308)));
}

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a rational fit of the ACES reference
// rendering and output transforms, per channel.
vec3 acesNarkowicz(vec3 x) {
    const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
    return (x * (a * x + b)) / (x * (c * x + d) + e);
}

// Khronos PBR Neutral tone mapper (2024), as published in
// github.com/KhronosGroup/ToneMapping, PBR_Neutral.
vec3 pbrNeutral(vec3 color) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < startCompression) {
        return color;
    }
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(color, vec3(newPeak), g);
}

// `toneMapper` (SL_TONEMAP_*) is a specialization constant at every call, so each pipeline
// keeps one case.
vec3 toneMap(vec3 x, uint toneMapper) {
    switch (toneMapper) {
        case SL_TONEMAP_REINHARD:
            return x / (1.0 + x);
        case SL_TONEMAP_ACES:
            return acesNarkowicz(x);
        case SL_TONEMAP_PBR_NEUTRAL:
            return pbrNeutral(x);
        default:  // SL_TONEMAP_CLAMP: the clamp below is all
            return x;
    }
}

// The display value in [0, 1] (before sRGB encoding) of the linear radiance at pixel column x.
vec3 displayValue(vec3 linear, int x, OutputConstants constants, uint toneMapper) {
    // NaN compares false everywhere; map it to 0 so it cannot reach the display.
    linear = clamp(mix(linear, vec3(0.0), isnan(linear)), 0.0, kMaxDisplayInput);
    linear = clamp(toneMap(linear * constants.exposureScale, toneMapper), 0.0, 1.0);
    // The split view's divider: two pixel columns, drawn on the display only (the linear
    // image stays the two halves' radiance).
    if (constants.dividerX >= 0 && (x == constants.dividerX || x == constants.dividerX - 1)) {
        linear = vec3(1.0);
    }
    return linear;
}

#endif
