#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace shadelab::testing {

// An analytic test scene: a UV sphere with exact vertex normals (v - c) / r above a square
// ground plane at y = 0. With exact vertex normals, the interpolated normal at any point of
// a sphere triangle is parallel to (p - c): its normalisation equals normalize(p - c) up to
// float rounding, which makes per-pixel checks tight.
struct SphereAndPlane {
    glm::vec3 center{0.0f, 1.0f, 0.0f};
    float radius = 1.0f;
    float planeHalfSize = 4.0f;
    int segments = 96;
    int rings = 48;
};

// A white material (c_diff = c_spec = 1, no emission) of the given metalness and shininess:
// under a uniform environment of radiance 1 it shows its directional albedo.
Material whiteMaterial(const char* name, float metalness, float shininess);

// Sphere triangles use material 0, plane triangles material 1 (if `planeMaterial` is given
// the plane gets it, else the sphere's).
Scene makeSphereAndPlane(const SphereAndPlane& shape, const Material& sphereMaterial,
                         const Material& planeMaterial);

// An axis-aligned quad in the plane z = `z`, facing +z (counter-clockwise seen from +z):
// x in [min.x, max.x], y in [min.y, max.y]. Texture coordinates run from uvTopLeft at
// (min.x, max.y) to uvBottomRight at (max.x, min.y), linearly (a mirrored mapping swaps them).
struct Quad {
    glm::vec2 min{-1.0f};
    glm::vec2 max{1.0f};
    float z = 0.0f;
    glm::vec2 uvTopLeft{0.0f, 0.0f};
    glm::vec2 uvBottomRight{1.0f, 1.0f};
    glm::vec4 tangent{0.0f};  // the same for all four vertices; zero: none
    glm::vec4 color{1.0f};    // vertex colour
    std::uint32_t material = 0;
};

// Appends the quad's two triangles as one draw of `quad.material` and updates the bounds.
void addQuad(Scene& scene, const Quad& quad);

// Appends a cube of edge `size` with its lowest corner at `offset` (no draw), counter-clockwise
// seen from outside, with four vertices of its own per face (split at the edges, as loaders
// split them at normal seams): only the positions tell that the faces meet.
void addCube(Scene& scene, glm::vec3 offset = glm::vec3(0.0f), float size = 1.0f);

// NEAREST magnification and minification from level 0 only: the sampling the reference
// comparisons of textured inputs use.
SamplerSettings nearestSampler(TextureWrap wrap = TextureWrap::Repeat);

// An 8-bit RGBA image from its texels, top row first.
TextureImage makeImage(std::uint32_t width, std::uint32_t height,
                       const std::vector<glm::u8vec4>& texels, const std::string& source);

// Appends the image and a texture reading it; returns the texture's index.
std::int32_t addTexture(Scene& scene, TextureImage image, bool srgb, SamplerSettings sampler);

}  // namespace shadelab::testing
