#pragma once

#include <exception>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <tiny_obj_loader.h>

#include "scene/obj/material_library.hpp"
#include "scene/obj/obj_text_check.hpp"
#include "scene/scene.hpp"

namespace shadelab {

// Reads the MTL files an OBJ names, for tinyobj::LoadObjWithCallback. Files resolve relative to
// the OBJ's folder and must stay inside it; a missing or unreadable library is only a warning
// (faces fall back to the default material), but a library with bad content rejects the model.
class MtlFileReader final : public tinyobj::MaterialReader {
  public:
    MtlFileReader(const std::filesystem::path& objPath, const std::string& objLabel,
                  const std::vector<MtllibReference>& references, MaterialLibrary& library,
                  std::vector<std::string>& warnings);

    // Always returns false, even after loading: tinyobjloader stops at the first library on an
    // mtllib line that loads, and we want every one of them. The materials go into our library,
    // not tinyobjloader's map, and usemtl names are resolved against that.
    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* materialMap, std::string* warn,
                    std::string* err) override;

    // Exceptions must not cross tinyobjloader's frames, so a rejection is kept and rethrown here
    // once parsing has returned.
    void rethrowFailure() const;
    bool failed() const { return failure_ != nullptr; }
    // Every library it tried to read, with its content hash (for the mesh cache).
    const std::vector<SourceFile>& files() const { return files_; }

  private:
    void load(const std::string& name);
    std::string where(const std::string& name) const;

    std::filesystem::path folder_;         // the OBJ's folder, absolute and normalised
    std::filesystem::path displayFolder_;  // the same as the user spelled it, for messages
    const std::string& objLabel_;
    const std::vector<MtllibReference>& references_;
    MaterialLibrary& library_;
    std::vector<std::string>& warnings_;
    std::set<std::filesystem::path> seen_;
    std::vector<SourceFile> files_;
    std::exception_ptr failure_;
};

}  // namespace shadelab
