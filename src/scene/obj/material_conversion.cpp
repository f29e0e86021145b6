#include "scene/obj/material_conversion.hpp"

#include <algorithm>

namespace shadelab {
namespace {

class Converter {
  public:
    Converter(const MtlMaterialInfo& info, const std::string& mtlLabel,
              std::vector<std::string>& warnings)
        : info_(info), mtlLabel_(mtlLabel), warnings_(warnings) {}

    // A colour key; `fallback` where the material does not set it. tinyobjloader reads a
    // one-number colour "Kd 0.5" as (0.5, 0, 0); the MTL format means grey.
    glm::vec3 colour(const char* key, const MtlKeyInfo& at, const tinyobj::real_t* rgb,
                     const glm::vec3& fallback) {
        if (!at.present()) {
            return fallback;
        }
        glm::vec3 value = at.singleValue ? glm::vec3(rgb[0]) : glm::vec3(rgb[0], rgb[1], rgb[2]);
        if (glm::any(glm::lessThan(value, glm::vec3(0.0f)))) {
            warn(at, std::string(key) + " has negative components; clamped to 0");
            value = glm::max(value, glm::vec3(0.0f));
        }
        return value;
    }

    float atLeastZero(const char* key, const MtlKeyInfo& at, float value) {
        if (value < 0.0f) {
            warn(at, std::string(key) + " " + number(value) + " is negative; clamped to 0");
            return 0.0f;
        }
        return value;
    }

    float unitRange(const char* key, const MtlKeyInfo& at, float value) {
        if (value < 0.0f || value > 1.0f) {
            const float clamped = std::clamp(value, 0.0f, 1.0f);
            warn(at, std::string(key) + " " + number(value) + " is outside [0, 1]; clamped to " +
                         number(clamped));
            return clamped;
        }
        return value;
    }

  private:
    static std::string number(float value) {
        std::string text = std::to_string(value);
        // std::to_string gives "1.500000"; trim the zeros for readability.
        text.erase(text.find_last_not_of('0') + 1);
        if (!text.empty() && text.back() == '.') {
            text.pop_back();
        }
        return text;
    }

    void warn(const MtlKeyInfo& at, const std::string& what) {
        warnings_.push_back(mtlLabel_ + ":" + std::to_string(at.line) + ": material '" +
                            info_.name + "': " + what);
    }

    const MtlMaterialInfo& info_;
    const std::string& mtlLabel_;
    std::vector<std::string>& warnings_;
};

}  // namespace

Material convertMaterial(const tinyobj::material_t& parsed, const MtlMaterialInfo& info,
                         const std::string& mtlLabel, std::vector<std::string>& warnings) {
    const Material defaults = defaultMaterial();
    Converter convert(info, mtlLabel, warnings);

    Material material;
    material.name = info.name;
    material.diffuse = convert.colour("Kd", info.kd, parsed.diffuse, defaults.diffuse);
    material.specular = convert.colour("Ks", info.ks, parsed.specular, defaults.specular);
    material.emissive = convert.colour("Ke", info.ke, parsed.emission, defaults.emissive);
    if (info.pm.present()) {
        material.metalness = convert.unitRange("Pm", info.pm, parsed.metallic);
    }
    // This project's convention: Pr is the Phong exponent directly (see scene.hpp); Ns is the
    // classic MTL spelling of the same thing.
    if (info.pr.present()) {
        material.shininess = convert.atLeastZero("Pr", info.pr, parsed.roughness);
    } else if (info.ns.present()) {
        material.shininess = convert.atLeastZero("Ns", info.ns, parsed.shininess);
    }
    return material;
}

}  // namespace shadelab
