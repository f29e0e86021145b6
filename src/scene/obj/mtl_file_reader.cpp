#include "scene/obj/mtl_file_reader.hpp"

#include "util/hash.hpp"

#include <algorithm>

#include "scene/model_paths.hpp"
#include "scene/text_input.hpp"
#include "util/errors.hpp"

namespace shadelab {
namespace {

std::string trimBlanks(const std::string& text) {
    const std::size_t begin = text.find_first_not_of(" \t");
    if (begin == std::string::npos) {
        return {};
    }
    return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

}  // namespace

MtlFileReader::MtlFileReader(const std::filesystem::path& objPath, const std::string& objLabel,
                             const std::vector<MtllibReference>& references,
                             MaterialLibrary& library, std::vector<std::string>& warnings)
    : displayFolder_(objPath.parent_path()),
      objLabel_(objLabel),
      references_(references),
      library_(library),
      warnings_(warnings) {
    folder_ =
        std::filesystem::absolute(displayFolder_.empty() ? "." : displayFolder_).lexically_normal();
}

bool MtlFileReader::operator()(const std::string& name, std::vector<tinyobj::material_t>*,
                               std::map<std::string, int>*, std::string*, std::string*) {
    if (failure_) {
        return false;
    }
    try {
        load(trimBlanks(name));
    } catch (...) {
        failure_ = std::current_exception();
    }
    return false;
}

void MtlFileReader::rethrowFailure() const {
    if (failure_) {
        std::rethrow_exception(failure_);
    }
}

void MtlFileReader::load(const std::string& name) {
    if (name.empty()) {
        return;  // tinyobjloader passes one for trailing blanks on the mtllib line
    }
    const std::filesystem::path resolved = (folder_ / name).lexically_normal();
    const std::string label = (displayFolder_ / name).lexically_normal().string();
    if (!isInsideFolder(resolved, folder_)) {
        warnings_.push_back(where(name) + ": material library '" + name +
                            "' is outside the model's folder and is not read");
        return;
    }
    if (!seen_.insert(resolved).second) {
        return;  // named again: its materials are already in the library
    }
    std::string text;
    try {
        text = readTextFile(resolved, label);
    } catch (const UserError& error) {
        // Recorded as absent: a mesh cache built now must not be used once the file appears.
        files_.push_back({resolved.string(), false, 0});
        warnings_.push_back(where(name) + ": material library not loaded (" + error.what() + ")");
        return;
    }
    files_.push_back({resolved.string(), true, hash64(text)});
    // Texture names resolve relative to the MTL file, and must stay in the model's folder.
    const MtlTextureFolders folders{resolved.parent_path(), folder_,
                                    std::filesystem::path(label).parent_path()};
    library_.addMtlText(text, label, warnings_, &folders);
}

// "<obj>:<line>" of the mtllib line that named `name`.
std::string MtlFileReader::where(const std::string& name) const {
    const auto reference = std::find_if(references_.begin(), references_.end(),
                                        [&](const MtllibReference& r) { return r.name == name; });
    if (reference == references_.end()) {
        return objLabel_;
    }
    return objLabel_ + ":" + std::to_string(reference->line);
}

}  // namespace shadelab
