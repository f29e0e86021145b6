#include "scene/obj/material_library.hpp"

#include <map>
#include <stdexcept>

#include <tiny_obj_loader.h>

#include "scene/obj/material_conversion.hpp"
#include "scene/obj/memory_stream.hpp"
#include "scene/obj/mtl_text_check.hpp"

namespace shadelab {

MaterialLibrary::MaterialLibrary() {
    entries_.push_back({defaultMaterial(), {}, {}});
}

void MaterialLibrary::addMtlText(std::string_view text, const std::string& mtlLabel,
                                 std::vector<std::string>& warnings,
                                 const MtlTextureFolders* folders) {
    MtlTextCheck check = checkMtlText(text, mtlLabel);
    warnings.insert(warnings.end(), check.warnings.begin(), check.warnings.end());
    if (check.materials.empty()) {
        return;
    }

    MemoryStream stream(check.body);
    std::map<std::string, int> parsedByName;
    std::vector<tinyobj::material_t> parsed;
    // LoadMtl's own warnings are about dissolve (d / Tr), which nothing here uses.
    std::string ignoredWarnings;
    std::string ignoredErrors;
    tinyobj::LoadMtl(&parsedByName, &parsed, &stream, &ignoredWarnings, &ignoredErrors);
    // LoadMtl keeps one material per newmtl, in order (the check rejects unnamed ones), so the
    // check's records line up with its output by position.
    if (parsed.size() != check.materials.size()) {
        throw std::logic_error("MTL check and tinyobj::LoadMtl disagree on the material count");
    }

    for (std::size_t i = 0; i < parsed.size(); ++i) {
        const MtlMaterialInfo& info = check.materials[i];
        const std::string definedAt = mtlLabel + ":" + std::to_string(info.line);
        if (const auto known = byName_.find(info.name); known != byName_.end()) {
            warnings.push_back(definedAt + ": material '" + info.name + "' is already defined at " +
                               entries_[known->second].definedAt +
                               "; the first definition is used");
            continue;
        }
        Entry entry;
        entry.material =
            convertMaterial(parsed[i], info, mtlLabel, entry.warnings, &textures_, folders);
        entry.definedAt = definedAt;
        byName_.emplace(info.name, static_cast<std::uint32_t>(entries_.size()));
        entries_.push_back(std::move(entry));
    }
}

std::optional<std::uint32_t> MaterialLibrary::find(std::string_view name) const {
    const auto it = byName_.find(std::string(name));
    if (it == byName_.end()) {
        return std::nullopt;
    }
    return it->second;
}

}  // namespace shadelab
