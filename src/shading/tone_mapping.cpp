#include "shading/tone_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadelab {

const std::vector<NamedValue>& toneMapperNames() {
    static const std::vector<NamedValue> names = {
        {"clamp", std::uint32_t(ToneMapper::Clamp),
         "clamp to [0, 1]: the specification's display transform"},
        {"reinhard", std::uint32_t(ToneMapper::Reinhard),
         "x / (1 + x) per channel (Reinhard et al. 2002)"},
        {"aces", std::uint32_t(ToneMapper::Aces),
         "Narkowicz 2015, \"ACES Filmic Tone Mapping Curve\": a fit of the ACES RRT + ODT"},
        {"pbr-neutral", std::uint32_t(ToneMapper::PbrNeutral),
         "Khronos PBR Neutral (2024): base colours up to 0.8 shown unchanged, highlights "
         "compressed and desaturated"},
    };
    return names;
}

std::string describeDisplay(const DisplaySettings& settings) {
    std::string text(nameOf(toneMapperNames(), std::uint32_t(settings.toneMapper)));
    if (settings.exposure != 0.0f) {
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), ", %+.2f EV", double(settings.exposure));
        text += buffer;
    }
    return text;
}

namespace {

// Khronos PBR Neutral tone mapper, as published (github.com/KhronosGroup/ToneMapping,
// PBR_Neutral): a toe offset for dark colours, then highlights above startCompression
// compressed towards 1 and blended towards white.
glm::vec3 pbrNeutral(glm::vec3 color) {
    const float startCompression = 0.8f - 0.04f;
    const float desaturation = 0.15f;
    const float x = std::min(color.r, std::min(color.g, color.b));
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    color -= offset;
    const float peak = std::max(color.r, std::max(color.g, color.b));
    if (peak < startCompression) {
        return color;
    }
    const float d = 1.0f - startCompression;
    const float newPeak = 1.0f - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    const float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
    return glm::mix(color, glm::vec3(newPeak), g);
}

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a rational fit of the ACES reference
// rendering and output transforms, per channel.
glm::vec3 acesNarkowicz(glm::vec3 x) {
    const float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
    return (x * (a * x + b)) / (x * (c * x + d) + e);
}

}  // namespace

glm::vec3 toneMap(glm::vec3 exposed, ToneMapper toneMapper) {
    switch (toneMapper) {
        case ToneMapper::Clamp:
            return exposed;
        case ToneMapper::Reinhard:
            return exposed / (1.0f + exposed);
        case ToneMapper::Aces:
            return acesNarkowicz(exposed);
        case ToneMapper::PbrNeutral:
            return pbrNeutral(exposed);
    }
    return exposed;
}

glm::vec3 displayLinear(glm::vec3 radiance, const DisplaySettings& settings) {
    for (int c = 0; c < 3; ++c) {
        radiance[c] =
            std::isnan(radiance[c]) ? 0.0f : std::clamp(radiance[c], 0.0f, kMaxDisplayInput);
    }
    const glm::vec3 exposed = radiance * std::exp2(settings.exposure);
    return glm::clamp(toneMap(exposed, settings.toneMapper), 0.0f, 1.0f);
}

float encodeSrgb(float linear) {
    return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

}  // namespace shadelab
