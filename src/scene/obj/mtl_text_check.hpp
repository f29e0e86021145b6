#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// Where one MTL statement appeared inside a material.
struct MtlKeyInfo {
    std::size_t line = 0;      // 0 = the material does not set it
    bool singleValue = false;  // a colour given as one number, meaning grey (r = g = b)

    bool present() const { return line != 0; }
};

// What the check saw of one newmtl block. The n-th entry describes the n-th material that
// tinyobj::LoadMtl returns for the same text.
struct MtlMaterialInfo {
    std::string name;  // blanks trimmed
    std::size_t line = 0;
    MtlKeyInfo kd, ks, ke, ns, pr, pm;
};

struct MtlTextCheck {
    std::string_view body;  // the text to parse: the input without a UTF-8 byte order mark
    std::vector<MtlMaterialInfo> materials;
    std::vector<std::string> warnings;  // "<label>:<line>: ..." lines
};

// Validates MTL text strictly (numbers where numbers belong, finite, within float range), before
// tinyobj::LoadMtl reads it. Throws UserError "<label>:<line>: <problem>".
MtlTextCheck checkMtlText(std::string_view text, const std::string& label);

}  // namespace shadelab
