#include "render/shading_config.hpp"

namespace shadelab {

PbrTerms effectiveTerms(ShadingModel model, const PbrTerms& chosen) {
    if (model == ShadingModel::PbrCustom) {
        return chosen;
    }
    return {Ndf::BlinnPhong, Masking::CookTorrance, DiffuseTerm::Lambert};
}

const std::vector<NamedValue>& shadingModelNames() {
    static const std::vector<NamedValue> names = {
        {"blinn-phong", static_cast<std::uint32_t>(ShadingModel::BlinnPhong),
         "modified (normalized) Blinn-Phong"},
        {"pbr", static_cast<std::uint32_t>(ShadingModel::Pbr),
         "microfacet PBR: Blinn-Phong NDF, Cook-Torrance masking, Lambert diffuse"},
        {"pbr-custom", static_cast<std::uint32_t>(ShadingModel::PbrCustom),
         "microfacet PBR with selectable terms (default: GGX NDF)"},
    };
    return names;
}

const std::vector<NamedValue>& ndfNames() {
    static const std::vector<NamedValue> names = {
        {"blinn-phong", static_cast<std::uint32_t>(Ndf::BlinnPhong), "normalized Blinn-Phong"},
        {"beckmann", static_cast<std::uint32_t>(Ndf::Beckmann), "Beckmann"},
        {"ggx", static_cast<std::uint32_t>(Ndf::Ggx), "GGX / Trowbridge-Reitz"},
    };
    return names;
}

const std::vector<NamedValue>& maskingNames() {
    static const std::vector<NamedValue> names = {
        {"cook-torrance", static_cast<std::uint32_t>(Masking::CookTorrance), "Cook-Torrance"},
        {"smith-ggx", static_cast<std::uint32_t>(Masking::SmithGgx),
         "Smith height-correlated (GGX)"},
        {"schlick-ggx", static_cast<std::uint32_t>(Masking::SchlickGgx), "Schlick-GGX (UE4)"},
    };
    return names;
}

const std::vector<NamedValue>& diffuseNames() {
    static const std::vector<NamedValue> names = {
        {"lambert", static_cast<std::uint32_t>(DiffuseTerm::Lambert), "Lambert times (1 - F)"},
        {"burley", static_cast<std::uint32_t>(DiffuseTerm::Burley), "Burley (Disney) diffuse"},
    };
    return names;
}

std::string_view nameOf(const std::vector<NamedValue>& table, std::uint32_t value) {
    for (const auto& entry : table) {
        if (entry.value == value) {
            return entry.name;
        }
    }
    return "?";
}

std::optional<std::uint32_t> valueOf(const std::vector<NamedValue>& table, std::string_view name) {
    for (const auto& entry : table) {
        if (entry.name == name) {
            return entry.value;
        }
    }
    return std::nullopt;
}

std::string joinNames(const std::vector<NamedValue>& table, std::string_view separator) {
    std::string out;
    for (const auto& entry : table) {
        if (!out.empty()) {
            out += separator;
        }
        out += entry.name;
    }
    return out;
}

std::string describeModel(ShadingModel model, const PbrTerms& terms) {
    std::string text(nameOf(shadingModelNames(), std::uint32_t(model)));
    if (model == ShadingModel::PbrCustom) {
        text += " (" + std::string(nameOf(ndfNames(), std::uint32_t(terms.ndf))) + ", " +
                std::string(nameOf(maskingNames(), std::uint32_t(terms.masking))) + ", " +
                std::string(nameOf(diffuseNames(), std::uint32_t(terms.diffuse))) + ")";
    }
    return text;
}

}  // namespace shadelab
