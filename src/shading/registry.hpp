#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "shading/geometry.hpp"
#include "shading/types.hpp"

// The shading vocabulary: every shading model, PBR term variant and debug view, defined once.
// Each enumerator below has exactly one row in registry.cpp (its name, help text, GLSL
// constant, CPU reference function and the models that offer it), and everything else is
// derived from the rows: the CLI's choices and help, the panel's combos, the viewer's key
// cycling (row order), the pipeline specialization constants, the CPU reference's dispatch,
// the GLSL constants and term dispatch (shaders/generated/, checked by a unit test) and the
// README's tables (checked by a unit test). README.md, "How to add a term", walks through it.
namespace shadelab {

enum class ShadingModel : std::uint32_t { BlinnPhong, Pbr, PbrCustom };
// The PBR terms, in the order the viewer's keys cycle through them.
enum class Ndf : std::uint32_t { BlinnPhong, Beckmann, Ggx, Gtr1 };
enum class Masking : std::uint32_t { CookTorrance, SmithGgx, SchlickGgx };
enum class DiffuseTerm : std::uint32_t { Lambert, Burley };
// What the scene pass writes: the shaded radiance or one quantity of it.
enum class View : std::uint32_t {
    Final,
    Normal,
    ViewDir,
    LightDir,
    HalfDir,
    Position,
    Ambient,
    Emissive,
    Diffuse,
    Specular,
    NDotL,
    NDotH,
    NDotV,
    HDotV,
    D,
    F,
    G,
    F0,
    // Inputs of textured materials (maps applied): README, "Textures, normal maps and alpha".
    Uv,
    BaseColor,
    Metalness,
    Roughness,
    Shininess,
    Occlusion,
    Alpha,
    Tangent,
    Bitangent,
    GeometricNormal,
};

// One choice of each PBR term. The defaults are pbr-custom's starting terms.
struct PbrTerms {
    Ndf ndf = Ndf::Ggx;
    Masking masking = Masking::CookTorrance;
    DiffuseTerm diffuse = DiffuseTerm::Lambert;
    // Multiple-scattering energy compensation (Kulla and Conty 2017): a further lobe from the
    // directional-albedo tables that returns the energy single scattering loses. README,
    // "Multiple scattering".
    bool multiscatter = false;
    bool operator==(const PbrTerms&) const = default;
};

// Everything that selects a scene-pass pipeline.
struct ShadingConfig {
    ShadingModel model = ShadingModel::BlinnPhong;
    View view = View::Final;
    PbrTerms terms;  // the user's choice; only pbr-custom evaluates it (see effectiveTerms)
    bool operator==(const ShadingConfig&) const = default;
};

namespace reference {
// What a term's CPU reference function reads. Dot products are raw (unclamped).
struct TermInputs {
    Dots dots;
    double shininess = 0.0;  // alpha_p
    double roughness = 1.0;  // a = roughnessFromShininess(alpha_p)
};
struct DiffuseInputs {
    TermInputs term;
    glm::dvec3 cMat{0.0};
    glm::dvec3 fresnel{0.0};  // Schlick F on h.v
    double metalness = 0.0;
};
// What a view's CPU reference function reads: the whole shading point and its lights.
struct ViewInputs {
    ShadingModel model;
    const MaterialParams& material;
    const PbrTerms& terms;
    const ShadingPoint& point;
    const SceneLighting& lighting;
    // The point's interpolated texture coordinate, tangent frame (zero where there is none)
    // and opacity; `point.normal` is then also the interpolated vertex normal (no normal map).
    glm::dvec2 uv{0.0};
    glm::dvec3 tangent{0.0};
    glm::dvec3 bitangent{0.0};
    double alpha = 1.0;
};
}  // namespace reference

// ---- The rows ----------------------------------------------------------------------------

struct ModelRow {
    ShadingModel id;
    std::string_view name;  // CLI / title name
    std::string_view help;
    std::string_view shader;  // base name of its .vert / .frag in shaders/
    bool microfacet;          // has D, F, G terms (and the views of them)
    // The terms the model evaluates: fixed ones, or nullopt for the user's choice (pbr-custom).
    // Unused without microfacet terms.
    std::optional<PbrTerms> fixedTerms;
};

struct NdfRow {
    Ndf id;
    std::string_view name;
    std::string_view help;
    std::string_view glslCall;  // in PBR.frag's scope: nDotH, shininess, a
    double (*reference)(const reference::TermInputs&);
};

struct MaskingRow {
    Masking id;
    std::string_view name;
    std::string_view help;
    std::string_view glslCall;  // nDotH, nDotV, nDotL, vDotH, a
    double (*reference)(const reference::TermInputs&);
    // The NDF whose microsurface the masking function is derived for; nullopt: any NDF.
    std::optional<Ndf> derivedFor;
};

struct DiffuseRow {
    DiffuseTerm id;
    std::string_view name;
    std::string_view help;
    std::string_view glslCall;  // cMat, f (Fresnel), nDotL, nDotV, lDotH, a, metalness
    glm::dvec3 (*reference)(const reference::DiffuseInputs&);
};

enum class ViewScope { EveryModel, MicrofacetModels };

struct ViewRow {
    View id;
    std::string_view name;
    std::string_view help;
    ViewScope scope;  // which models offer the view
    glm::dvec3 (*reference)(const reference::ViewInputs&);
};

// The tables, in enumerator order (which is also the viewer's cycling order).
std::span<const ModelRow> models();
std::span<const NdfRow> ndfs();
std::span<const MaskingRow> maskings();
std::span<const DiffuseRow> diffuses();
std::span<const ViewRow> views();

const ModelRow& rowOf(ShadingModel id);
const NdfRow& rowOf(Ndf id);
const MaskingRow& rowOf(Masking id);
const DiffuseRow& rowOf(DiffuseTerm id);
const ViewRow& rowOf(View id);

// The GLSL constant of a row: its kind's prefix and its name in upper case, '-' as '_'
// ("n-dot-l" view: SL_VIEW_N_DOT_L); its value is the enumerator's.
std::string glslConstant(std::string_view prefix, std::string_view name);
inline constexpr std::string_view kNdfPrefix = "SL_NDF_";
inline constexpr std::string_view kMaskingPrefix = "SL_MASKING_";
inline constexpr std::string_view kDiffusePrefix = "SL_DIFFUSE_";
inline constexpr std::string_view kViewPrefix = "SL_VIEW_";

// ---- Derived -----------------------------------------------------------------------------

// True for a model that evaluates the user's choice of terms (pbr-custom).
bool takesChosenTerms(ShadingModel model);
// The terms a model really uses: a model's fixed terms, else the choice.
PbrTerms effectiveTerms(ShadingModel model, const PbrTerms& chosen);
bool viewOffered(View view, ShadingModel model);
// The views of `model`, in cycling order ("final" first).
std::vector<View> viewsFor(ShadingModel model);
// False where `masking` is derived for another NDF than `ndf` (Smith's GGX Lambda with a
// Beckmann D): the product is then not a matched microfacet model.
bool maskingMatches(Masking masking, Ndf ndf);

// Names, help and values of one table, for the CLI, the panel and messages.
struct NamedValue {
    std::string_view name;
    std::uint32_t value;
    std::string help;
};
std::vector<NamedValue> modelChoices();
std::vector<NamedValue> ndfChoices();
std::vector<NamedValue> maskingChoices();  // help marks the NDFs each one does not match
std::vector<NamedValue> diffuseChoices();
std::vector<NamedValue> viewChoices();

std::string_view nameOf(const std::vector<NamedValue>& table, std::uint32_t value);
std::optional<std::uint32_t> valueOf(const std::vector<NamedValue>& table, std::string_view name);
std::string joinNames(const std::vector<NamedValue>& table, std::string_view separator = "|");

template <typename Row>
std::optional<decltype(Row::id)> findNamed(std::span<const Row> rows, std::string_view name) {
    for (const Row& row : rows) {
        if (row.name == name) {
            return row.id;
        }
    }
    return std::nullopt;
}

// The row `step` places after (or, negative, before) `id`, wrapping around.
template <typename Id, typename Row>
Id cycled(std::span<const Row> rows, Id id, int step) {
    const int count = int(rows.size());
    return rows[std::size_t(((int(id) + step) % count + count) % count)].id;
}

// "blinn-phong", "pbr" or "pbr-custom (ggx, cook-torrance, lambert)": the model as the
// window title and logs name it.
std::string describeModel(ShadingModel model, const PbrTerms& terms);
// "smith-ggx is not the matching masking function for beckmann", or empty.
std::string maskingMismatchNote(const PbrTerms& terms);

// The generated GLSL: shaders/generated/shading_vocabulary.glsl (every constant) and
// shaders/generated/pbr_terms.glsl (PBR.frag's term dispatch on the specialization constants).
std::string vocabularyGlsl();
std::string pbrTermsGlsl();

}  // namespace shadelab
