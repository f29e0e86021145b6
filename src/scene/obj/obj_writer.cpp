#include "scene/obj/obj_writer.hpp"

#include "util/format.hpp"

#include <cmath>
#include <numbers>

namespace shadelab {

namespace {

std::string vec3Text(const glm::vec3& v, int decimals) {
    return formatNumber(v.x, decimals) + " " + formatNumber(v.y, decimals) + " " +
           formatNumber(v.z, decimals);
}

}  // namespace

void ObjWriter::comment(const std::string& text) {
    body_ += "# " + text + "\n";
}
void ObjWriter::object(const std::string& name) {
    body_ += "o " + name + "\n";
}
void ObjWriter::useMaterial(const std::string& name) {
    body_ += "usemtl " + name + "\n";
}

int ObjWriter::addPosition(const glm::vec3& p) {
    body_ += "v " + vec3Text(p, 4) + "\n";
    return ++positions_;
}

int ObjWriter::addNormal(const glm::vec3& n) {
    body_ += "vn " + vec3Text(glm::normalize(n), 4) + "\n";
    return ++normals_;
}

void ObjWriter::face(const std::vector<int>& positions, const std::vector<int>& normals) {
    body_ += "f";
    for (std::size_t i = 0; i < positions.size(); ++i) {
        body_.append(" ").append(std::to_string(positions[i]));
        body_.append("//").append(std::to_string(normals[i]));
    }
    body_ += "\n";
}

void ObjWriter::sphere(const glm::vec3& center, float radius, int segments, int rings) {
    // Vertex (ring r, segment s); the poles are single vertices. Faces wind counter-
    // clockwise seen from outside.
    std::vector<int> position;
    std::vector<int> normal;
    auto direction = [&](int ring, int segment) {
        const double theta = std::numbers::pi * ring / rings;
        const double phi = 2.0 * std::numbers::pi * segment / segments;
        return glm::vec3(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                         float(-std::sin(theta) * std::sin(phi)));
    };
    const int top = addPosition(center + glm::vec3(0, radius, 0));
    const int topNormal = addNormal({0, 1, 0});
    std::vector<std::vector<int>> ringPositions(rings + 1), ringNormals(rings + 1);
    for (int ring = 1; ring < rings; ++ring) {
        for (int segment = 0; segment < segments; ++segment) {
            const glm::vec3 d = direction(ring, segment);
            ringPositions[ring].push_back(addPosition(center + radius * d));
            ringNormals[ring].push_back(addNormal(d));
        }
    }
    const int bottom = addPosition(center - glm::vec3(0, radius, 0));
    const int bottomNormal = addNormal({0, -1, 0});
    for (int s = 0; s < segments; ++s) {
        const int next = (s + 1) % segments;
        face({top, ringPositions[1][s], ringPositions[1][next]},
             {topNormal, ringNormals[1][s], ringNormals[1][next]});
    }
    for (int ring = 1; ring + 1 < rings; ++ring) {
        for (int s = 0; s < segments; ++s) {
            const int next = (s + 1) % segments;
            face({ringPositions[ring][s], ringPositions[ring + 1][s], ringPositions[ring + 1][next],
                  ringPositions[ring][next]},
                 {ringNormals[ring][s], ringNormals[ring + 1][s], ringNormals[ring + 1][next],
                  ringNormals[ring][next]});
        }
    }
    for (int s = 0; s < segments; ++s) {
        const int next = (s + 1) % segments;
        face({ringPositions[rings - 1][s], bottom, ringPositions[rings - 1][next]},
             {ringNormals[rings - 1][s], bottomNormal, ringNormals[rings - 1][next]});
    }
}

void ObjWriter::plane(const glm::vec3& center, float halfX, float halfZ, int cells) {
    const int up = addNormal({0, 1, 0});
    const int first = positions_ + 1;
    for (int row = 0; row <= cells; ++row) {
        for (int column = 0; column <= cells; ++column) {
            const float x = -halfX + 2.0f * halfX * float(column) / float(cells);
            const float z = -halfZ + 2.0f * halfZ * float(row) / float(cells);
            addPosition(center + glm::vec3(x, 0, z));
        }
    }
    auto index = [&](int row, int column) { return first + row * (cells + 1) + column; };
    for (int row = 0; row < cells; ++row) {
        for (int column = 0; column < cells; ++column) {
            // Counter-clockwise seen from above (+Y).
            face({index(row, column), index(row + 1, column), index(row + 1, column + 1),
                  index(row, column + 1)},
                 {up, up, up, up});
        }
    }
}

void ObjWriter::box(const glm::vec3& center, const glm::vec3& halfSize) {
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int axis = 0; axis < 3; ++axis) {
        for (const float sign : {1.0f, -1.0f}) {
            const glm::vec3 n = sign * axes[axis];
            const glm::vec3 u = sign * axes[(axis + 1) % 3];
            const glm::vec3 w = axes[(axis + 2) % 3];
            const int normal = addNormal(n);
            const glm::vec3 c = center + n * halfSize;
            const glm::vec3 du = u * halfSize;
            const glm::vec3 dw = w * halfSize;
            const int a = addPosition(c - du - dw);
            const int b = addPosition(c + du - dw);
            const int d = addPosition(c + du + dw);
            const int e = addPosition(c - du + dw);
            face({a, b, d, e}, {normal, normal, normal, normal});
        }
    }
}

std::string ObjWriter::text(const std::string& mtlFile) const {
    std::string out;
    if (!mtlFile.empty()) {
        out += "mtllib " + mtlFile + "\n";
    }
    return out + body_;
}

std::string writeMtl(const std::vector<Material>& materials) {
    std::string out = "# Pr is the shininess alpha_p and Pm the metalness.\n";
    for (const auto& m : materials) {
        out += "\nnewmtl " + m.name + "\n";
        out += "Kd " + vec3Text(m.diffuse, 4) + "\n";
        out += "Ks " + vec3Text(m.specular, 4) + "\n";
        out += "Ke " + vec3Text(m.emissive, 4) + "\n";
        out += "Pr " + formatNumber(m.shininess, 4) + "\n";
        out += "Pm " + formatNumber(m.metalness, 4) + "\n";
    }
    return out;
}

}  // namespace shadelab
