#include "scene/tangents.hpp"

#include <cmath>
#include <vector>

namespace shadelab {

namespace {

// A unit vector orthogonal to the unit vector n.
glm::vec3 anyOrthogonal(const glm::vec3& n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

}  // namespace

void generateTangents(std::span<Vertex> vertices, std::span<const std::uint32_t> indices) {
    std::vector<glm::vec3> tangentSum(vertices.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> bitangentSum(vertices.size(), glm::vec3(0.0f));
    std::vector<char> used(vertices.size(), 0);
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t i0 = indices[t];
        const std::uint32_t i1 = indices[t + 1];
        const std::uint32_t i2 = indices[t + 2];
        if (i0 >= vertices.size() || i1 >= vertices.size() || i2 >= vertices.size()) {
            continue;
        }
        used[i0] = used[i1] = used[i2] = 1;
        const Vertex& a = vertices[i0];
        const glm::vec3 e1 = vertices[i1].position - a.position;
        const glm::vec3 e2 = vertices[i2].position - a.position;
        // v' = -v: the gradient along v' is "up the image", the bitangent's direction.
        const float du1 = vertices[i1].uv.x - a.uv.x;
        const float dv1 = -(vertices[i1].uv.y - a.uv.y);
        const float du2 = vertices[i2].uv.x - a.uv.x;
        const float dv2 = -(vertices[i2].uv.y - a.uv.y);
        const float determinant = du1 * dv2 - du2 * dv1;
        if (!(std::abs(determinant) > 1e-20f)) {
            continue;
        }
        // dP/du and dP/dv', scaled by the determinant's magnitude so that larger triangles
        // weigh more (the sign is kept: it carries the handedness).
        const float sign = determinant > 0.0f ? 1.0f : -1.0f;
        const glm::vec3 tangent = (e1 * dv2 - e2 * dv1) * sign;
        const glm::vec3 bitangent = (e2 * du1 - e1 * du2) * sign;
        if (!std::isfinite(glm::dot(tangent, tangent)) ||
            !std::isfinite(glm::dot(bitangent, bitangent))) {
            continue;
        }
        for (const std::uint32_t i : {i0, i1, i2}) {
            tangentSum[i] += tangent;
            bitangentSum[i] += bitangent;
        }
    }
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        if (!used[i]) {
            continue;
        }
        Vertex& vertex = vertices[i];
        const glm::vec3 n = vertex.normal;
        glm::vec3 t = tangentSum[i] - n * glm::dot(n, tangentSum[i]);
        const float length = glm::length(t);
        if (!(length > 1e-12f) || !std::isfinite(length)) {
            vertex.tangent = glm::vec4(anyOrthogonal(n), 1.0f);
            continue;
        }
        t /= length;
        const float w = glm::dot(glm::cross(n, t), bitangentSum[i]) < 0.0f ? -1.0f : 1.0f;
        vertex.tangent = glm::vec4(t, w);
    }
}

}  // namespace shadelab
