#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

enum class ShadingModel : std::uint32_t { BlinnPhong, Pbr, PbrCustom };
// Values match the SL_NDF_* / SL_MASKING_* / SL_DIFFUSE_* specialization constants.
enum class Ndf : std::uint32_t { BlinnPhong = 0, Beckmann = 1, Ggx = 2 };
enum class Masking : std::uint32_t { CookTorrance = 0, SmithGgx = 1, SchlickGgx = 2 };
enum class DiffuseTerm : std::uint32_t { Lambert = 0, Burley = 1 };

struct PbrTerms {
    Ndf ndf = Ndf::Ggx;
    Masking masking = Masking::CookTorrance;
    DiffuseTerm diffuse = DiffuseTerm::Lambert;
    bool operator==(const PbrTerms&) const = default;
};

// The terms a model really uses: the spec's PBR model has fixed terms; only pbr-custom
// takes the user's choice.
PbrTerms effectiveTerms(ShadingModel model, const PbrTerms& chosen);

// Everything that selects a scene-pass pipeline.
struct ShadingConfig {
    ShadingModel model = ShadingModel::BlinnPhong;
    std::uint32_t view = 0;  // SL_VIEW_*
    PbrTerms terms;          // used by ShadingModel::PbrCustom
    bool operator==(const ShadingConfig&) const = default;
};

// Name tables for the CLI, the window title and messages.
struct NamedValue {
    std::string_view name;
    std::uint32_t value;
    std::string_view description;
};
const std::vector<NamedValue>& shadingModelNames();
const std::vector<NamedValue>& ndfNames();
const std::vector<NamedValue>& maskingNames();
const std::vector<NamedValue>& diffuseNames();

std::string_view nameOf(const std::vector<NamedValue>& table, std::uint32_t value);
std::optional<std::uint32_t> valueOf(const std::vector<NamedValue>& table, std::string_view name);
std::string joinNames(const std::vector<NamedValue>& table, std::string_view separator = "|");

// "blinn-phong", "pbr" or "pbr-custom (ggx, cook-torrance, lambert)": the model as the
// window title and logs name it.
std::string describeModel(ShadingModel model, const PbrTerms& terms);

}  // namespace shadelab
