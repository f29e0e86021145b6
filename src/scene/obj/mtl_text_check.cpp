#include "scene/obj/mtl_text_check.hpp"

#include <algorithm>
#include <array>

#include "scene/obj/line_checker.hpp"
#include "scene/obj/text_lines.hpp"
#include "scene/obj/text_numbers.hpp"
#include "scene/text_input.hpp"
#include "util/errors.hpp"

namespace shadelab {
namespace {

constexpr std::array<std::string_view, 6> kColourKeys = {"Ka", "Kd", "Ks", "Ke", "Kt", "Tf"};
constexpr std::array<std::string_view, 11> kScalarKeys = {"Ns", "Ni", "d",   "Tr",    "Pr",    "Pm",
                                                          "Ps", "Pc", "Pcr", "aniso", "anisor"};
constexpr std::array<std::string_view, 5> kTextureKeys = {"bump", "disp", "refl", "norm", "decal"};

template <std::size_t N>
bool isOneOf(std::string_view key, const std::array<std::string_view, N>& keys) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// The texture keys the material conversion reads (README, "Models and textures").
constexpr std::array<std::string_view, 10> kSupportedTextureKeys = {
    "map_Kd", "map_Ks", "map_Ke",   "map_Pr",   "map_Pm",
    "map_d",  "norm",   "map_Bump", "map_bump", "bump"};

bool isTextureKey(std::string_view key) {
    return key.starts_with("map_") || isOneOf(key, kTextureKeys);
}

class MtlChecker : LineChecker {
  public:
    explicit MtlChecker(const std::string& label) : LineChecker(label) {}

    MtlTextCheck run(std::string_view text) {
        result_.body = checkTextEncoding(text, label_);
        forEachStatement(result_.body, [this](std::string_view key, TokenReader& tokens) {
            checkStatement(key, tokens);
        });
        addSummaryWarnings();
        result_.warnings = takeWarnings();
        return std::move(result_);
    }

  private:
    void checkStatement(std::string_view key, TokenReader& tokens) {
        if (key == "newmtl") {
            const std::string_view name = tokens.remainder();
            if (name.empty()) {
                fail("newmtl needs a material name");
            }
            result_.materials.push_back({std::string(name), line_, {}, {}, {}, {}, {}, {}});
            return;
        }
        if (isTextureKey(key)) {
            if (isOneOf(key, kSupportedTextureKeys) && !tokens.remainder().empty()) {
                return;
            }
            if (textureLines_++ == 0) {
                firstTextureLine_ = line_;
            }
            return;
        }
        if (isOneOf(key, kColourKeys)) {
            const std::size_t n = checkNumbers(tokens);
            if (n != 1 && n != 3) {
                fail(std::string(key) + " takes 1 or 3 numbers, found " + std::to_string(n));
            }
            record(key, n == 1);
        } else if (isOneOf(key, kScalarKeys)) {
            const std::size_t n = checkNumbers(tokens);
            if (n != 1) {
                fail(std::string(key) + " takes 1 number, found " + std::to_string(n));
            }
            record(key, false);
        } else if (key == "illum") {
            std::string_view value;
            if (!tokens.next(value) || !parseIntToken(value, nullptr) || tokens.next(value)) {
                fail("illum takes one integer");
            }
            record(key, false);
        } else {
            noteUnknown(key);
        }
    }

    std::size_t checkNumbers(TokenReader& tokens) const {
        std::size_t n = 0;
        std::string_view token;
        while (tokens.next(token)) {
            const NumberStatus status = checkFloatToken(token);
            if (status != NumberStatus::ok) {
                fail(describeBadNumber(token, status));
            }
            ++n;
        }
        return n;
    }

    // Remembers where the keys the material conversion cares about were set.
    void record(std::string_view key, bool singleValue) {
        if (result_.materials.empty()) {
            if (settingsBeforeFirstMaterial_++ == 0) {
                warn(line_, "settings before the first newmtl are ignored");
            }
            return;
        }
        MtlMaterialInfo& material = result_.materials.back();
        MtlKeyInfo* info = key == "Kd"   ? &material.kd
                           : key == "Ks" ? &material.ks
                           : key == "Ke" ? &material.ke
                           : key == "Ns" ? &material.ns
                           : key == "Pr" ? &material.pr
                           : key == "Pm" ? &material.pm
                                         : nullptr;
        if (info != nullptr) {
            *info = {line_, singleValue};  // a repeated key wins, as in tinyobjloader
        }
    }

    void noteUnknown(std::string_view key) {
        if (unknownLines_++ == 0) {
            firstUnknownLine_ = line_;
        }
        if (std::find(unknownKeys_.begin(), unknownKeys_.end(), key) == unknownKeys_.end() &&
            unknownKeys_.size() < 8) {
            unknownKeys_.emplace_back(key.substr(0, 40));
        }
    }

    void addSummaryWarnings() {
        if (textureLines_ > 0) {
            warn(firstTextureLine_, "unsupported texture maps are ignored (" +
                                        std::to_string(textureLines_) + " line(s))");
        }
        if (unknownLines_ > 0) {
            std::string keys;
            for (const auto& key : unknownKeys_) {
                keys += (keys.empty() ? "" : ", ") + key;
            }
            warn(firstUnknownLine_, "ignored " + std::to_string(unknownLines_) +
                                        " line(s) with unsupported statements: " + keys);
        }
    }

    MtlTextCheck result_;
    std::size_t textureLines_ = 0;
    std::size_t firstTextureLine_ = 0;
    std::size_t unknownLines_ = 0;
    std::size_t firstUnknownLine_ = 0;
    std::size_t settingsBeforeFirstMaterial_ = 0;
    std::vector<std::string> unknownKeys_;
};

}  // namespace

MtlTextCheck checkMtlText(std::string_view text, const std::string& label) {
    return MtlChecker(label).run(text);
}

}  // namespace shadelab
