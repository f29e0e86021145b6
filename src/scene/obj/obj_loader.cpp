#include "scene/obj/obj_loader.hpp"

#include <chrono>
#include <exception>
#include <unordered_set>
#include <vector>

#include <tiny_obj_loader.h>

#include "scene/obj/material_library.hpp"
#include "scene/obj/memory_stream.hpp"
#include "scene/obj/mesh_builder.hpp"
#include "scene/obj/mtl_file_reader.hpp"
#include "scene/obj/obj_text_check.hpp"
#include "scene/obj/triangulate.hpp"
#include "scene/tangents.hpp"
#include "scene/text_input.hpp"

namespace shadelab {
namespace {

// State shared by the tinyobjloader callbacks.
struct ParseContext {
    MeshBuilder& builder;
    const MaterialLibrary& library;
    const ObjTextCheck& check;
    const std::string& label;
    std::vector<std::string>& warnings;
    const MtlFileReader* reader;  // null when parsing from memory
    std::size_t usemtlCount = 0;
    std::unordered_set<std::string> unknownMaterials;
    std::vector<ObjCorner> corners;  // scratch for one face
    std::exception_ptr failure;
};

// Runs one callback body. Exceptions must not unwind through tinyobjloader, so the first one
// is kept and everything after it skipped; it is rethrown once parsing returns.
template <typename Body>
void guarded(void* user, Body&& body) {
    auto& context = *static_cast<ParseContext*>(user);
    if (context.failure || (context.reader != nullptr && context.reader->failed())) {
        return;
    }
    try {
        body(context);
    } catch (...) {
        context.failure = std::current_exception();
    }
}

void onVertex(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
              tinyobj::real_t) {
    guarded(user, [&](ParseContext& context) { context.builder.addPosition({x, y, z}); });
}

void onNormal(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z) {
    guarded(user, [&](ParseContext& context) { context.builder.addNormal({x, y, z}); });
}

void onTexcoord(void* user, tinyobj::real_t u, tinyobj::real_t v, tinyobj::real_t) {
    guarded(user, [&](ParseContext& context) { context.builder.addTexcoord({u, v}); });
}

void onFace(void* user, tinyobj::index_t* indices, int count) {
    guarded(user, [&](ParseContext& context) {
        context.corners.clear();
        for (int i = 0; i < count; ++i) {
            context.corners.push_back(
                {indices[i].vertex_index, indices[i].normal_index, indices[i].texcoord_index});
        }
        context.builder.addFace(context.corners);
    });
}

std::string_view trimBlanks(std::string_view text) {
    const std::size_t begin = text.find_first_not_of(" \t");
    if (begin == std::string_view::npos) {
        return {};
    }
    return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

// tinyobjloader's material id is ignored: its map stays empty (see MtlFileReader), names are
// looked up in our library instead.
void onUsemtl(void* user, const char* rawName, int) {
    guarded(user, [&](ParseContext& context) {
        const std::string_view name = trimBlanks(rawName);
        const std::size_t ordinal = context.usemtlCount++;
        if (const auto id = context.library.find(name)) {
            context.builder.setMaterial(*id);
            return;
        }
        context.builder.setMaterial(MaterialLibrary::kDefaultId);
        if (context.unknownMaterials.emplace(name).second) {
            std::string where = context.label;
            if (ordinal < context.check.usemtlLines.size()) {
                where += ':';
                where += std::to_string(context.check.usemtlLines[ordinal]);
            }
            context.warnings.push_back(where + ": usemtl names unknown material '" +
                                       std::string(name) + "'; using the default material");
        }
    });
}

// Streams the checked OBJ text through tinyobjloader into `scene`.
void parseChecked(const ObjTextCheck& check, const std::string& label,
                  const MaterialLibrary& library, MtlFileReader* reader, Scene& scene) {
    MeshBuilder builder(label);
    ParseContext context{builder, library, check, label, scene.warnings, reader, 0, {}, {}, {}};

    tinyobj::callback_t callbacks;
    callbacks.vertex_cb = onVertex;
    callbacks.normal_cb = onNormal;
    callbacks.texcoord_cb = onTexcoord;
    callbacks.index_cb = onFace;
    callbacks.usemtl_cb = onUsemtl;
    MemoryStream stream(check.body);
    // Its warnings and errors only concern mtllib handling, which MtlFileReader reports itself.
    tinyobj::LoadObjWithCallback(stream, callbacks, &context, reader, nullptr, nullptr);
    if (reader != nullptr) {
        reader->rethrowFailure();
    }
    if (context.failure) {
        std::rethrow_exception(context.failure);
    }

    const auto buildStart = std::chrono::steady_clock::now();
    const std::vector<std::uint32_t> materialIds = builder.build(scene);
    scene.load.processMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - buildStart)
            .count();
    library.textures().fill(scene);
    for (const std::uint32_t id : materialIds) {
        scene.materials.push_back(library.material(id));
        const auto& conversionWarnings = library.warnings(id);
        scene.warnings.insert(scene.warnings.end(), conversionWarnings.begin(),
                              conversionWarnings.end());
    }
    // Normal maps need tangents; OBJ has none to give.
    bool normalMapped = false;
    for (const Material& material : scene.materials) {
        normalMapped = normalMapped || material.normalMap.present();
    }
    if (normalMapped) {
        generateTangents(scene.vertices, scene.indices);
    }
    computeBounds(scene);
}

ObjTextCheckOptions checkOptions() {
    ObjTextCheckOptions options;
    options.longPolygonVertices = Triangulator::kMaxEarClipVertices;
    return options;
}

}  // namespace

Scene loadObjFile(const std::filesystem::path& path) {
    return loadObjFileText(path, readTextFile(path, path.string()));
}

Scene loadObjFileText(const std::filesystem::path& path, std::string_view text) {
    const std::string label = path.string();
    ObjTextCheck check = checkObjText(text, label, checkOptions());

    Scene scene;
    scene.name = path.stem().string();
    scene.warnings = std::move(check.warnings);
    MaterialLibrary library;
    MtlFileReader reader(path, label, check.mtllibs, library, scene.warnings);
    parseChecked(check, label, library, &reader, scene);
    scene.materialFiles = reader.files();
    return scene;
}

Scene loadObjFromText(std::string_view objText, std::string_view mtlText,
                      const std::string& label) {
    ObjTextCheck check = checkObjText(objText, label, checkOptions());

    Scene scene;
    scene.name = label;
    scene.warnings = std::move(check.warnings);
    MaterialLibrary library;
    library.addMtlText(mtlText, label + ".mtl", scene.warnings);
    parseChecked(check, label, library, nullptr, scene);
    return scene;
}

}  // namespace shadelab
