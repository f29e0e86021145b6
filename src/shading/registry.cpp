#include "shading/registry.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "shading/models.hpp"
#include "shading/terms.hpp"

namespace shadelab {

namespace {

using reference::DiffuseInputs;
using reference::TermInputs;
using reference::ViewInputs;

// ---- Models --------------------------------------------------------------------------------

constexpr std::array kModels{
    ModelRow{ShadingModel::BlinnPhong, "blinn-phong", "modified (normalized) Blinn-Phong",
             "BlinnPhong", false, std::nullopt},
    ModelRow{ShadingModel::Pbr, "pbr",
             "microfacet PBR: Blinn-Phong NDF, Cook-Torrance masking, Lambert diffuse", "PBR", true,
             PbrTerms{Ndf::BlinnPhong, Masking::CookTorrance, DiffuseTerm::Lambert}},
    ModelRow{ShadingModel::PbrCustom, "pbr-custom",
             "microfacet PBR with selectable terms (default: GGX NDF)", "PBR", true, std::nullopt},
};

// ---- Terms: NDFs D(h), masking-shadowing G(l, v), diffuse lobes ----------------------------

const std::array kNdfs{
    NdfRow{
        Ndf::BlinnPhong, "blinn-phong", "normalized Blinn-Phong", "ndfBlinnPhong(nDotH, shininess)",
        [](const TermInputs& in) { return reference::ndfBlinnPhong(in.dots.nDotH, in.shininess); }},
    NdfRow{
        Ndf::Beckmann, "beckmann", "Beckmann", "ndfBeckmann(nDotH, a)",
        [](const TermInputs& in) { return reference::ndfBeckmann(in.dots.nDotH, in.roughness); }},
    NdfRow{Ndf::Ggx, "ggx", "GGX / Trowbridge-Reitz", "ndfGgx(nDotH, a)",
           [](const TermInputs& in) { return reference::ndfGgx(in.dots.nDotH, in.roughness); }},
    NdfRow{Ndf::Gtr1, "gtr1", "Berry / Burley's GTR with gamma = 1", "ndfGtr1(nDotH, a)",
           [](const TermInputs& in) { return reference::ndfGtr1(in.dots.nDotH, in.roughness); }},
};

const std::array kMaskings{
    MaskingRow{Masking::CookTorrance, "cook-torrance", "Cook-Torrance",
               "maskingCookTorrance(nDotH, nDotV, nDotL, vDotH)",
               [](const TermInputs& in) {
                   return reference::maskingCookTorrance(in.dots.nDotH, in.dots.nDotV,
                                                         in.dots.nDotL, in.dots.hDotV);
               },
               std::nullopt},
    MaskingRow{Masking::SmithGgx, "smith-ggx", "Smith height-correlated (GGX)",
               "maskingSmithGgx(nDotV, nDotL, a)",
               [](const TermInputs& in) {
                   return reference::maskingSmithGgx(in.dots.nDotV, in.dots.nDotL, in.roughness);
               },
               Ndf::Ggx},
    MaskingRow{Masking::SchlickGgx, "schlick-ggx", "Schlick-GGX (UE4)",
               "maskingSchlickGgx(nDotV, nDotL, a)",
               [](const TermInputs& in) {
                   return reference::maskingSchlickGgx(in.dots.nDotV, in.dots.nDotL, in.roughness);
               },
               Ndf::Ggx},
};

const std::array kDiffuses{
    DiffuseRow{DiffuseTerm::Lambert, "lambert", "Lambert times (1 - F)",
               "diffuseLambert(cMat, f, metalness)",
               [](const DiffuseInputs& in) {
                   return reference::diffuseLambert(in.cMat, in.fresnel, in.metalness);
               }},
    DiffuseRow{DiffuseTerm::Burley, "burley", "Burley (Disney) diffuse",
               "diffuseBurley(cMat, nDotL, nDotV, lDotH, a, metalness)",
               [](const DiffuseInputs& in) {
                   return reference::diffuseBurley(in.cMat, in.term.dots.nDotL, in.term.dots.nDotV,
                                                   in.term.dots.lDotH, in.term.roughness,
                                                   in.metalness);
               }},
};

// ---- Views ---------------------------------------------------------------------------------

glm::dvec3 viewDirection(const ViewInputs& in) {
    return reference::safeNormalize(in.lighting.camera - in.point.position, in.point.normal);
}

// l towards light 0; 0 without lights.
glm::dvec3 lightDirection(const ViewInputs& in) {
    if (in.lighting.lights.empty()) {
        return glm::dvec3(0.0);
    }
    return reference::safeNormalize(in.lighting.lights.front().position - in.point.position,
                                    in.point.normal);
}

template <reference::Term which>
glm::dvec3 termView(const ViewInputs& in) {
    return reference::term(in.model, which, in.material, in.terms, in.point, in.lighting);
}

using reference::Term;
constexpr ViewScope kEvery = ViewScope::EveryModel;
constexpr ViewScope kMicrofacet = ViewScope::MicrofacetModels;

const std::array kViews{
    ViewRow{View::Final, "final", "shaded radiance L_o, all active lights", kEvery,
            [](const ViewInputs& in) {
                return reference::shade(in.model, in.material, in.terms, in.point, in.lighting);
            }},
    ViewRow{View::Normal, "normal", "unit shading normal n, after normal mapping (red = x)", kEvery,
            [](const ViewInputs& in) { return in.point.normal; }},
    ViewRow{View::ViewDir, "view-dir", "unit direction v towards the camera", kEvery,
            viewDirection},
    ViewRow{View::LightDir, "light-dir", "unit direction l towards light 0", kEvery,
            lightDirection},
    ViewRow{View::HalfDir, "half-dir", "unit half vector h of l and v (light 0)", kEvery,
            [](const ViewInputs& in) {
                if (in.lighting.lights.empty()) {
                    return glm::dvec3(0.0);
                }
                return reference::halfVector(in.point.normal, viewDirection(in),
                                             lightDirection(in));
            }},
    ViewRow{View::Position, "position", "world-space position", kEvery,
            [](const ViewInputs& in) { return in.point.position; }},
    ViewRow{View::Ambient, "ambient",
            "ambient term c_ambient * c_diff * occlusion, or the environment term (occlusion "
            "multiplying its diffuse part)",
            kEvery, termView<Term::Ambient>},
    ViewRow{View::Emissive, "emissive", "emission c_emit (emissive map applied)", kEvery,
            termView<Term::Emissive>},
    ViewRow{View::Diffuse, "diffuse", "diffuse part of light 0's contribution", kEvery,
            termView<Term::Diffuse>},
    ViewRow{View::Specular, "specular", "specular part of light 0's contribution", kEvery,
            termView<Term::Specular>},
    ViewRow{View::NDotL, "n-dot-l", "(n.l)+ for light 0", kEvery, termView<Term::NDotL>},
    ViewRow{View::NDotH, "n-dot-h", "(n.h)+ for light 0", kEvery, termView<Term::NDotH>},
    ViewRow{View::NDotV, "n-dot-v", "(n.v)+", kEvery, termView<Term::NDotV>},
    ViewRow{View::HDotV, "h-dot-v", "h.v for light 0", kEvery, termView<Term::HDotV>},
    ViewRow{View::D, "D", "normal distribution D(h) for light 0", kMicrofacet, termView<Term::D>},
    ViewRow{View::F, "F", "Fresnel F (Schlick) for light 0", kMicrofacet, termView<Term::F>},
    ViewRow{View::G, "G", "masking G(l, v) for light 0", kMicrofacet, termView<Term::G>},
    ViewRow{View::F0, "F0", "base reflectivity F0", kMicrofacet, termView<Term::F0>},
    ViewRow{View::Uv, "uv", "texture coordinate (u, v, 0)", kEvery,
            [](const ViewInputs& in) { return glm::dvec3(in.uv, 0.0); }},
    ViewRow{View::BaseColor, "base-color",
            "c_diff / c_mat: factor x base-colour map x vertex colour", kEvery,
            [](const ViewInputs& in) { return in.material.diffuse; }},
    ViewRow{View::Metalness, "metalness", "metalness M (map applied)", kEvery,
            [](const ViewInputs& in) { return glm::dvec3(in.material.metalness); }},
    ViewRow{View::Roughness, "roughness", "roughness a = sqrt(2 / (alpha_p + 2))", kEvery,
            [](const ViewInputs& in) {
                return glm::dvec3(std::max(std::sqrt(2.0 / (in.material.shininess + 2.0)), 1e-3));
            }},
    ViewRow{View::Shininess, "shininess", "shininess alpha_p (roughness map applied)", kEvery,
            [](const ViewInputs& in) { return glm::dvec3(in.material.shininess); }},
    ViewRow{View::Occlusion, "occlusion", "ambient occlusion factor 1 + strength (texel - 1)",
            kEvery, [](const ViewInputs& in) { return glm::dvec3(in.material.occlusion); }},
    ViewRow{View::Alpha, "alpha", "opacity (factor x base-colour alpha x opacity map)", kEvery,
            [](const ViewInputs& in) { return glm::dvec3(in.alpha); }},
    ViewRow{View::Tangent, "tangent", "unit tangent T of the normal-mapping frame", kEvery,
            [](const ViewInputs& in) { return in.tangent; }},
    ViewRow{View::Bitangent, "bitangent", "unit bitangent B (the normal map's +y)", kEvery,
            [](const ViewInputs& in) { return in.bitangent; }},
    ViewRow{View::GeometricNormal, "geometric-normal",
            "unit interpolated vertex normal, before normal mapping", kEvery,
            [](const ViewInputs& in) { return in.point.normal; }},
};

// Rows are looked up by their enumerator's value: each table must list them in order.
template <typename Table>
const Table& checkedOrder(const Table& rows) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (std::size_t(rows[i].id) != i) {
            throw std::logic_error("shading registry: row " + std::string(rows[i].name) +
                                   " is out of enumerator order");
        }
    }
    return rows;
}

template <typename Row, std::size_t N, typename Id>
const Row& lookUp(const std::array<Row, N>& rows, Id id) {
    static const auto& checked = checkedOrder(rows);
    const std::size_t index = std::size_t(id);
    if (index >= N) {
        throw std::out_of_range("shading registry: no row for value " + std::to_string(index));
    }
    return checked[index];
}

template <typename Row, std::size_t N>
std::vector<NamedValue> choicesOf(const std::array<Row, N>& rows) {
    std::vector<NamedValue> choices;
    for (const Row& row : rows) {
        choices.push_back({row.name, std::uint32_t(row.id), std::string(row.help)});
    }
    return choices;
}

}  // namespace

std::span<const ModelRow> models() {
    return checkedOrder(kModels);
}
std::span<const NdfRow> ndfs() {
    return checkedOrder(kNdfs);
}
std::span<const MaskingRow> maskings() {
    return checkedOrder(kMaskings);
}
std::span<const DiffuseRow> diffuses() {
    return checkedOrder(kDiffuses);
}
std::span<const ViewRow> views() {
    return checkedOrder(kViews);
}

const ModelRow& rowOf(ShadingModel id) {
    return lookUp(kModels, id);
}
const NdfRow& rowOf(Ndf id) {
    return lookUp(kNdfs, id);
}
const MaskingRow& rowOf(Masking id) {
    return lookUp(kMaskings, id);
}
const DiffuseRow& rowOf(DiffuseTerm id) {
    return lookUp(kDiffuses, id);
}
const ViewRow& rowOf(View id) {
    return lookUp(kViews, id);
}

std::string glslConstant(std::string_view prefix, std::string_view name) {
    std::string constant(prefix);
    for (const char c : name) {
        constant += c == '-' ? '_' : char(std::toupper(static_cast<unsigned char>(c)));
    }
    return constant;
}

bool takesChosenTerms(ShadingModel model) {
    return rowOf(model).microfacet && !rowOf(model).fixedTerms;
}

PbrTerms effectiveTerms(ShadingModel model, const PbrTerms& chosen) {
    return rowOf(model).fixedTerms.value_or(chosen);
}

bool viewOffered(View view, ShadingModel model) {
    return rowOf(view).scope == ViewScope::EveryModel || rowOf(model).microfacet;
}

std::vector<View> viewsFor(ShadingModel model) {
    std::vector<View> offered;
    for (const ViewRow& row : views()) {
        if (viewOffered(row.id, model)) {
            offered.push_back(row.id);
        }
    }
    return offered;
}

bool maskingMatches(Masking masking, Ndf ndf) {
    const std::optional<Ndf> derivedFor = rowOf(masking).derivedFor;
    return !derivedFor || *derivedFor == ndf;
}

std::vector<NamedValue> modelChoices() {
    return choicesOf(kModels);
}
std::vector<NamedValue> ndfChoices() {
    return choicesOf(kNdfs);
}
std::vector<NamedValue> maskingChoices() {
    std::vector<NamedValue> choices = choicesOf(kMaskings);
    for (NamedValue& choice : choices) {
        std::string foreign;
        for (const NdfRow& ndf : ndfs()) {
            if (!maskingMatches(Masking(choice.value), ndf.id)) {
                foreign += (foreign.empty() ? "" : ", ") + std::string(ndf.name);
            }
        }
        if (!foreign.empty()) {
            choice.help += "; not the matching masking function for " + foreign;
        }
    }
    return choices;
}
std::vector<NamedValue> diffuseChoices() {
    return choicesOf(kDiffuses);
}
std::vector<NamedValue> viewChoices() {
    std::vector<NamedValue> choices = choicesOf(kViews);
    for (NamedValue& choice : choices) {
        if (rowOf(View(choice.value)).scope == ViewScope::MicrofacetModels) {
            choice.help += " (PBR models only)";
        }
    }
    return choices;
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
    std::string text(rowOf(model).name);
    if (takesChosenTerms(model)) {
        text += " (" + std::string(rowOf(terms.ndf).name) + ", " +
                std::string(rowOf(terms.masking).name) + ", " +
                std::string(rowOf(terms.diffuse).name) +
                (terms.multiscatter ? ", multiscatter" : "") + ")";
    }
    return text;
}

std::string maskingMismatchNote(const PbrTerms& terms) {
    if (maskingMatches(terms.masking, terms.ndf)) {
        return {};
    }
    return std::string(rowOf(terms.masking).name) + " is not the matching masking function for " +
           std::string(rowOf(terms.ndf).name);
}

namespace {

constexpr std::string_view kGeneratedNote =
    "// Generated from src/shading/registry.cpp; do not edit. After changing the registry:\n"
    "//   cmake --build --preset release --target update-shading-glsl\n"
    "// (the unit test Registry.GeneratedGlslIsCurrent fails until this file matches).\n";

template <typename Row>
void appendDefines(std::string& out, std::span<const Row> rows, std::string_view prefix) {
    for (const Row& row : rows) {
        out += "#define " + glslConstant(prefix, row.name) + " " +
               std::to_string(std::uint32_t(row.id)) + "\n";
    }
}

// `type name(parameters)` returning the call of the row whose constant `selector` holds.
template <typename Row>
void appendDispatch(std::string& out, std::span<const Row> rows, std::string_view prefix,
                    std::string_view selector, std::string_view signature,
                    std::string_view unreachable) {
    out += std::string(signature) + " {\n";
    for (const Row& row : rows) {
        out += "    if (" + std::string(selector) + " == " + glslConstant(prefix, row.name) +
               ") {\n        return " + std::string(row.glslCall) + ";\n    }\n";
    }
    out += "    return " + std::string(unreachable) + ";  // every value has a branch above\n}\n";
}

}  // namespace

std::string vocabularyGlsl() {
    std::string out(kGeneratedNote);
    out +=
        "// The values of the specialization constants SL_SPEC_VIEW, SL_SPEC_NDF,\n"
        "// SL_SPEC_MASKING and SL_SPEC_DIFFUSE: one per registry row.\n"
        "#ifndef SHADING_VOCABULARY_GLSL\n#define SHADING_VOCABULARY_GLSL\n\n";
    appendDefines(out, ndfs(), kNdfPrefix);
    out += "\n";
    appendDefines(out, maskings(), kMaskingPrefix);
    out += "\n";
    appendDefines(out, diffuses(), kDiffusePrefix);
    out += "\n";
    appendDefines(out, views(), kViewPrefix);
    out += "\n#endif\n";
    return out;
}

std::string pbrTermsGlsl() {
    std::string out(kGeneratedNote);
    out +=
        "// PBR.frag's terms: each pipeline fixes them as specialization constants, so the\n"
        "// compiler keeps one branch of each function and no fragment branches on them.\n"
        "#ifndef PBR_TERMS_GLSL\n#define PBR_TERMS_GLSL\n\n"
        "#include \"brdf.glsl\"\n#include \"generated/shading_vocabulary.glsl\"\n"
        "#include \"shared/gpu_types.h\"\n\n";
    out += "layout(constant_id = SL_SPEC_NDF) const uint kNdf = " +
           glslConstant(kNdfPrefix, ndfs().front().name) + ";\n";
    out += "layout(constant_id = SL_SPEC_MASKING) const uint kMasking = " +
           glslConstant(kMaskingPrefix, maskings().front().name) + ";\n";
    out += "layout(constant_id = SL_SPEC_DIFFUSE) const uint kDiffuse = " +
           glslConstant(kDiffusePrefix, diffuses().front().name) + ";\n\n";
    appendDispatch(out, ndfs(), kNdfPrefix, "kNdf",
                   "float selectedNdf(float nDotH, float shininess, float a)", "0.0");
    out += "\n";
    appendDispatch(out, maskings(), kMaskingPrefix, "kMasking",
                   "float selectedMasking(float nDotH, float nDotV, float nDotL, float vDotH, "
                   "float a)",
                   "0.0");
    out += "\n";
    appendDispatch(out, diffuses(), kDiffusePrefix, "kDiffuse",
                   "vec3 selectedDiffuse(vec3 cMat, vec3 f, float nDotL, float nDotV, float "
                   "lDotH, float a, float metalness)",
                   "vec3(0.0)");
    out += "\n#endif\n";
    return out;
}

}  // namespace shadelab
