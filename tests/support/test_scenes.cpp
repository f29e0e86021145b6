#include "test_scenes.hpp"

#include <array>
#include <utility>

#include <cmath>
#include <numbers>

namespace shadelab::testing {

Material whiteMaterial(const char* name, float metalness, float shininess) {
    Material m;
    m.name = name;
    m.diffuse = glm::vec3(1.0f);
    m.specular = glm::vec3(1.0f);
    m.emissive = glm::vec3(0.0f);
    m.metalness = metalness;
    m.shininess = shininess;
    return m;
}

Scene makeSphereAndPlane(const SphereAndPlane& shape, const Material& sphereMaterial,
                         const Material& planeMaterial) {
    Scene scene;
    scene.name = "sphere-and-plane";
    scene.materials = {sphereMaterial, planeMaterial};

    for (int ring = 0; ring <= shape.rings; ++ring) {
        const double theta = std::numbers::pi * ring / shape.rings;
        for (int segment = 0; segment <= shape.segments; ++segment) {
            const double phi = 2.0 * std::numbers::pi * segment / shape.segments;
            const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::cos(theta),
                               std::sin(theta) * std::sin(phi));
            Vertex v;
            v.position = glm::vec3(glm::dvec3(shape.center) + double(shape.radius) * d);
            v.normal = glm::vec3(d);
            scene.vertices.push_back(v);
        }
    }
    const auto index = [&](int ring, int segment) {
        return std::uint32_t(ring * (shape.segments + 1) + segment);
    };
    for (int ring = 0; ring < shape.rings; ++ring) {
        for (int segment = 0; segment < shape.segments; ++segment) {
            const std::uint32_t a = index(ring, segment), b = index(ring + 1, segment),
                                c = index(ring + 1, segment + 1), d = index(ring, segment + 1);
            scene.indices.insert(scene.indices.end(), {a, c, b, a, d, c});
        }
    }
    scene.draws.push_back({0, std::uint32_t(scene.indices.size()), 0});

    const std::uint32_t first = std::uint32_t(scene.vertices.size());
    const float h = shape.planeHalfSize;
    for (const glm::vec2 corner :
         {glm::vec2(-h, -h), glm::vec2(h, -h), glm::vec2(h, h), glm::vec2(-h, h)}) {
        scene.vertices.push_back({{corner.x, 0.0f, corner.y}, {0.0f, 1.0f, 0.0f}});
    }
    const std::uint32_t planeStart = std::uint32_t(scene.indices.size());
    scene.indices.insert(scene.indices.end(),
                         {first, first + 2, first + 1, first, first + 3, first + 2});
    scene.draws.push_back({planeStart, 6, 1});
    computeBounds(scene);
    return scene;
}

void addCube(Scene& scene, glm::vec3 offset, float size) {
    // Each face: its normal axis and sign; corners go counter-clockwise around the normal.
    const std::array<std::pair<int, float>, 6> faces{
        {{0, 1.0f}, {0, -1.0f}, {1, 1.0f}, {1, -1.0f}, {2, 1.0f}, {2, -1.0f}}};
    for (const auto& [axis, sign] : faces) {
        const int u = (axis + 1) % 3;
        const int v = (axis + 2) % 3;
        const auto first = std::uint32_t(scene.vertices.size());
        const std::array<glm::vec2, 4> square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
        for (const glm::vec2& corner : square) {
            glm::vec3 p(0.0f);
            p[axis] = sign > 0 ? 1.0f : 0.0f;
            // Swapping u and v on the negative side keeps the winding outward.
            p[u] = sign > 0 ? corner.x : corner.y;
            p[v] = sign > 0 ? corner.y : corner.x;
            glm::vec3 normal(0.0f);
            normal[axis] = sign;
            scene.vertices.push_back({offset + size * p, normal});
        }
        for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) {
            scene.indices.push_back(first + i);
        }
    }
}

void addQuad(Scene& scene, const Quad& quad) {
    const auto first = std::uint32_t(scene.vertices.size());
    const glm::vec2 corners[] = {{quad.min.x, quad.min.y},
                                 {quad.max.x, quad.min.y},
                                 {quad.max.x, quad.max.y},
                                 {quad.min.x, quad.max.y}};
    for (const glm::vec2& corner : corners) {
        Vertex v;
        v.position = {corner.x, corner.y, quad.z};
        v.normal = {0.0f, 0.0f, 1.0f};
        const float s = (corner.x - quad.min.x) / (quad.max.x - quad.min.x);
        const float t = (quad.max.y - corner.y) / (quad.max.y - quad.min.y);
        v.uv = glm::mix(quad.uvTopLeft, quad.uvBottomRight, glm::vec2(s, t));
        v.tangent = quad.tangent;
        v.color = quad.color;
        scene.vertices.push_back(v);
    }
    const auto start = std::uint32_t(scene.indices.size());
    scene.indices.insert(scene.indices.end(),
                         {first, first + 1, first + 2, first, first + 2, first + 3});
    scene.draws.push_back({start, 6, quad.material});
    computeBounds(scene);
}

SamplerSettings nearestSampler(TextureWrap wrap) {
    SamplerSettings sampler;
    sampler.wrapU = wrap;
    sampler.wrapV = wrap;
    sampler.magFilter = TextureFilter::Nearest;
    sampler.minFilter = TextureFilter::Nearest;
    sampler.mipFilter = TextureFilter::Nearest;
    sampler.mipmaps = false;
    return sampler;
}

TextureImage makeImage(std::uint32_t width, std::uint32_t height,
                       const std::vector<glm::u8vec4>& texels, const std::string& source) {
    TextureImage image;
    image.source = source;
    image.width = width;
    image.height = height;
    for (const glm::u8vec4& texel : texels) {
        image.pixels.insert(image.pixels.end(), {texel.r, texel.g, texel.b, texel.a});
    }
    return image;
}

std::int32_t addTexture(Scene& scene, TextureImage image, bool srgb, SamplerSettings sampler) {
    scene.images.push_back(std::move(image));
    scene.textures.push_back({std::uint32_t(scene.images.size() - 1), srgb, sampler});
    return std::int32_t(scene.textures.size() - 1);
}

}  // namespace shadelab::testing
