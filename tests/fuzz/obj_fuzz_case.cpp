#include "obj_fuzz_case.hpp"

#include <cmath>
#include <string>

#include "scene/obj/obj_loader.hpp"
#include "util/errors.hpp"

namespace shadelab::fuzz {
namespace {

bool isFinite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool isNonNegative(const glm::vec3& v) {
    return v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f;
}

// main() prints every message as "shadelab: <message>" on one line, so a message must not
// break the line, and it must say which file it is about.
std::string messageViolation(std::string_view kind, const std::string& message) {
    if (message.empty()) {
        return std::string(kind) + " is empty";
    }
    if (message.find_first_of("\r\n") != std::string::npos) {
        return std::string(kind) + " spans several lines: " + message;
    }
    const std::string label = kFuzzLabel;
    if (!message.starts_with(label + ":") && !message.starts_with(label + ".mtl:")) {
        return std::string(kind) + " does not name the model: " + message;
    }
    return {};
}

std::string drawViolation(const Scene& scene) {
    if (scene.draws.empty()) {
        return "no draws";
    }
    if (scene.materials.size() != scene.draws.size()) {
        return "materials and draws differ in number";
    }
    std::size_t next = 0;
    for (std::size_t i = 0; i < scene.draws.size(); ++i) {
        const DrawRange& draw = scene.draws[i];
        if (draw.firstIndex != next || draw.indexCount == 0 || draw.indexCount % 3 != 0) {
            return "draw " + std::to_string(i) + " is not a non-empty run of whole triangles";
        }
        if (draw.materialIndex != i) {
            return "draw " + std::to_string(i) + " uses material " +
                   std::to_string(draw.materialIndex);
        }
        next += draw.indexCount;
    }
    if (next != scene.indices.size()) {
        return "draws do not cover the index buffer";
    }
    return {};
}

std::string vertexViolation(const Scene& scene) {
    if (scene.indices.empty() || scene.indices.size() % 3 != 0) {
        return "index count " + std::to_string(scene.indices.size()) + " is not whole triangles";
    }
    for (const std::uint32_t index : scene.indices) {
        if (index >= scene.vertices.size()) {
            return "index " + std::to_string(index) + " is past the last vertex";
        }
    }
    Bounds bounds{scene.vertices.front().position, scene.vertices.front().position};
    for (std::size_t i = 0; i < scene.vertices.size(); ++i) {
        const Vertex& vertex = scene.vertices[i];
        if (!isFinite(vertex.position)) {
            return "vertex " + std::to_string(i) + " has a non-finite position";
        }
        // The shaders take normals as unit vectors; the loader promises them.
        const float length = glm::length(glm::dvec3(vertex.normal));
        if (!isFinite(vertex.normal) || !(std::abs(length - 1.0f) <= 1e-3f)) {
            return "vertex " + std::to_string(i) + " has a normal of length " +
                   std::to_string(length);
        }
        bounds.min = glm::min(bounds.min, vertex.position);
        bounds.max = glm::max(bounds.max, vertex.position);
    }
    if (bounds.min != scene.bounds.min || bounds.max != scene.bounds.max) {
        return "bounds do not match the vertices";
    }
    return {};
}

std::string materialViolation(const Scene& scene) {
    for (const Material& material : scene.materials) {
        const std::string name = "material '" + material.name + "'";
        if (!isFinite(material.diffuse) || !isFinite(material.specular) ||
            !isFinite(material.emissive) || !isNonNegative(material.diffuse) ||
            !isNonNegative(material.specular) || !isNonNegative(material.emissive)) {
            return name + " has a negative or non-finite colour";
        }
        if (!std::isfinite(material.shininess) || material.shininess < 0.0f) {
            return name + " has shininess " + std::to_string(material.shininess);
        }
        if (!(material.metalness >= 0.0f && material.metalness <= 1.0f)) {
            return name + " has metalness " + std::to_string(material.metalness);
        }
    }
    return {};
}

}  // namespace

ObjFuzzInput splitObjFuzzInput(std::string_view data) {
    const std::size_t separator = data.find('\0');
    if (separator == std::string_view::npos) {
        return {data, {}};
    }
    return {data.substr(0, separator), data.substr(separator + 1)};
}

std::string sceneViolation(const Scene& scene, std::string_view warningPrefix) {
    for (const std::string& warning : scene.warnings) {
        std::string violation;
        if (warningPrefix.empty()) {
            violation = messageViolation("a warning", warning);
        } else if (warning.find_first_of("\r\n") != std::string::npos) {
            violation = "a warning spans several lines: " + warning;
        } else if (!warning.starts_with(warningPrefix)) {
            violation = "a warning does not name a file of the model: " + warning;
        }
        if (!violation.empty()) {
            return violation;
        }
    }
    if (std::string violation = vertexViolation(scene); !violation.empty()) {
        return violation;
    }
    if (std::string violation = drawViolation(scene); !violation.empty()) {
        return violation;
    }
    return materialViolation(scene);
}

ObjFuzzResult runObjFuzzCase(std::string_view data) {
    const ObjFuzzInput input = splitObjFuzzInput(data);
    ObjFuzzResult result;
    Scene scene;
    try {
        scene = loadObjFromText(input.obj, input.mtl, kFuzzLabel);
    } catch (const UserError& error) {
        result.error = error.what();
        result.violation = messageViolation("the error", result.error);
        return result;
    }
    result.loaded = true;
    result.violation = sceneViolation(scene);
    return result;
}

}  // namespace shadelab::fuzz
