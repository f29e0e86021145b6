#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

// Material parameters as the shading models use them (see README, "Materials"):
// MTL Kd -> diffuse (c_diff / c_mat), Ks -> specular (c_spec), Ke -> emissive (c_emit),
// Pr -> shininess (alpha_p, the spec's convention), Pm -> metalness (M).
struct Material {
    std::string name;
    glm::vec3 diffuse{0.8f};
    glm::vec3 specular{0.04f};
    glm::vec3 emissive{0.0f};
    float shininess = 32.0f;
    float metalness = 0.0f;
};

// The material given to faces with no usemtl, or a usemtl naming no known material.
Material defaultMaterial();

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;  // unit length
};

// A run of triangles sharing one material: one draw call.
struct DrawRange {
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;
    std::uint32_t materialIndex = 0;
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};

    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 size() const { return max - min; }
};

// Where the time of loading a scene went (shadelab bench reports it).
struct LoadStats {
    bool cacheHit = false;
    double readMs = 0.0;     // reading and parsing the OBJ/MTL text, or reading the cache
    double processMs = 0.0;  // building the indexed mesh and optimising it (0 on a cache hit)
};

// A file a scene was built from, as the mesh cache checks it: its content hash, or absent.
struct SourceFile {
    std::string path;
    bool present = false;
    std::uint64_t hash = 0;
};

// A scene ready for upload: one indexed triangle list in world space, triangles grouped by
// material so that each DrawRange is contiguous.
struct Scene {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<DrawRange> draws;
    std::vector<Material> materials;
    Bounds bounds;
    std::vector<std::string> warnings;      // non-fatal problems found while loading
    std::vector<SourceFile> materialFiles;  // the MTL files the OBJ named, read or not
    LoadStats load;

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Recomputes `bounds` from the vertices.
void computeBounds(Scene& scene);

}  // namespace shadelab
