#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shading/registry.hpp"

namespace shadelab {

// How the output pass maps exposed linear radiance to the displayable range [0, 1] (README,
// "Tone mapping and exposure"). Values match the SL_TONEMAP_* constants of the output pass.
enum class ToneMapper : std::uint32_t { Clamp = 0, Reinhard = 1, Aces = 2, PbrNeutral = 3 };

const std::vector<NamedValue>& toneMapperNames();

// What the output pass does to the scene image before it is encoded for display. The
// defaults (clamp, 0 EV) reproduce the specification's images bit for bit.
struct DisplaySettings {
    float exposure = 0.0f;  // EV: the radiance is scaled by 2^exposure before tone mapping
    ToneMapper toneMapper = ToneMapper::Clamp;
    bool operator==(const DisplaySettings&) const = default;
};

// "clamp" or "aces, +1.5 EV": the settings as the window title and logs name them.
std::string describeDisplay(const DisplaySettings& settings);

// The largest radiance the output pass passes to a tone mapper (the largest half float):
// above it the rational operators would overflow to inf / inf.
inline constexpr float kMaxDisplayInput = 65504.0f;

// The CPU counterpart of shaders/output.frag, evaluated in float as the shader does: NaN and
// negative radiance become 0, the rest is capped at kMaxDisplayInput, scaled by 2^EV, tone
// mapped and clamped to [0, 1]. The result is linear; encodeSrgb() turns it into display
// values.
glm::vec3 toneMap(glm::vec3 exposed, ToneMapper toneMapper);
glm::vec3 displayLinear(glm::vec3 radiance, const DisplaySettings& settings);

// The sRGB transfer function (IEC 61966-2-1) on a value in [0, 1].
float encodeSrgb(float linear);

}  // namespace shadelab
