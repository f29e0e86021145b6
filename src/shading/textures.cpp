#include "shading/textures.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "shading/conversions.hpp"

namespace shadelab::reference {

namespace {

constexpr int kBaseColor = 0, kSpecular = 1, kEmissive = 2, kRoughness = 3, kMetalness = 4,
              kNormal = 5, kOcclusion = 6, kOpacity = 7;  // SL_SLOT_*

const TextureSlot& slotOf(const Material& material, int slot) {
    const TextureSlot* slots[] = {&material.baseColor,    &material.specularMap,
                                  &material.emissiveMap,  &material.roughnessMap,
                                  &material.metalnessMap, &material.normalMap,
                                  &material.occlusionMap, &material.opacityMap};
    return *slots[slot];
}

double channelOf(const glm::dvec4& texel, const Material& material, int slot) {
    return texel[int(std::min(slotOf(material, slot).channel, 3u))];
}

}  // namespace

double srgbToLinear(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

glm::dvec2 slotCoordinate(const TextureSlot& slot, const glm::dvec2& uv) {
    const double c = std::cos(double(slot.rotation));
    const double s = std::sin(double(slot.rotation));
    const glm::dvec2 scaled = uv * glm::dvec2(slot.scale);
    return glm::dvec2(c * scaled.x + s * scaled.y, -s * scaled.x + c * scaled.y) +
           glm::dvec2(slot.offset);
}

std::uint32_t wrappedTexelIndex(double coordinate, std::uint32_t size, TextureWrap wrap) {
    const auto n = std::int64_t(size);
    const auto i = std::int64_t(std::floor(coordinate * double(size)));
    switch (wrap) {
        case TextureWrap::Repeat:
            return std::uint32_t(((i % n) + n) % n);
        case TextureWrap::MirroredRepeat: {
            // Mirrored repeat: (-1 - i) on odd periods, as Vulkan's mirror(i) does.
            const std::int64_t period = ((i % (2 * n)) + 2 * n) % (2 * n);
            return std::uint32_t(period < n ? period : 2 * n - 1 - period);
        }
        case TextureWrap::ClampToEdge:
            return std::uint32_t(std::clamp<std::int64_t>(i, 0, n - 1));
    }
    return 0;
}

glm::dvec4 nearestTexel(const TextureImage& image, bool srgb, const SamplerSettings& sampler,
                        const glm::dvec2& uv) {
    const std::uint32_t x = wrappedTexelIndex(uv.x, image.width, sampler.wrapU);
    const std::uint32_t y = wrappedTexelIndex(uv.y, image.height, sampler.wrapV);
    const std::size_t index = (std::size_t(y) * image.width + x) * 4;
    glm::dvec4 texel;
    for (int c = 0; c < 4; ++c) {
        double value;
        if (image.sixteenBit) {
            std::uint16_t v;
            std::memcpy(&v, image.pixels.data() + (index + std::size_t(c)) * 2, 2);
            value = v / 65535.0;
        } else {
            value = image.pixels[index + std::size_t(c)] / 255.0;
        }
        texel[c] = srgb && c < 3 ? srgbToLinear(value) : value;
    }
    return texel;
}

double shininessFromRoughness(double r) {
    const double r2 = r * r;
    return 2.0 / std::max(r2 * r2, 1e-6) - 2.0;
}

glm::dvec3 perturbedNormal(const glm::dvec3& n, const glm::dvec3& t, const glm::dvec3& b,
                           const glm::dvec3& texel, double scale) {
    glm::dvec3 m = texel * 2.0 - 1.0;
    m.x *= scale;
    m.y *= scale;
    return glm::normalize(t * m.x + b * m.y + n * m.z);
}

SlotTexels lookUpTexels(const Scene& scene, const Material& material, const glm::dvec2& uv) {
    SlotTexels texels;
    for (int slot = 0; slot < int(texels.size()); ++slot) {
        const TextureSlot& s = slotOf(material, slot);
        if (!s.present()) {
            continue;
        }
        const Texture& texture = scene.textures.at(std::size_t(s.texture));
        texels[std::size_t(slot)] = nearestTexel(scene.images.at(texture.image), texture.srgb,
                                                 texture.sampler, slotCoordinate(s, uv));
    }
    return texels;
}

TexturedInputs applyTextures(const Material& material, const SlotTexels& texels,
                             const glm::dvec4& vertexColor) {
    TexturedInputs out;
    out.params = toReference(material);
    out.alpha = double(material.opacity) * vertexColor.a;
    out.params.diffuse *= glm::dvec3(vertexColor);
    if (const auto& t = texels[kBaseColor]) {
        out.params.diffuse *= glm::dvec3(*t);
        out.alpha *= t->a;
    }
    if (const auto& t = texels[kSpecular]) {
        out.params.specular *= glm::dvec3(*t);
    }
    if (const auto& t = texels[kEmissive]) {
        out.params.emissive *= glm::dvec3(*t);
    }
    if (const auto& t = texels[kRoughness]) {
        out.params.shininess = shininessFromRoughness(channelOf(*t, material, kRoughness) *
                                                      double(material.roughnessFactor));
    }
    if (const auto& t = texels[kMetalness]) {
        out.params.metalness *= channelOf(*t, material, kMetalness);
    }
    if (const auto& t = texels[kOcclusion]) {
        out.params.occlusion =
            1.0 + double(material.occlusionStrength) * (channelOf(*t, material, kOcclusion) - 1.0);
    }
    if (const auto& t = texels[kOpacity]) {
        out.alpha *= channelOf(*t, material, kOpacity);
    }
    (void)kNormal;  // the normal map enters through perturbedNormal()
    return out;
}

}  // namespace shadelab::reference
