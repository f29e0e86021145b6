#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace shadelab {

// Builds Wavefront OBJ text from simple primitives, with exact vertex normals. Used by the
// scene generators; numbers are written locale-independently, so output is reproducible
// byte for byte.
class ObjWriter {
  public:
    void comment(const std::string& text);
    void object(const std::string& name);
    void useMaterial(const std::string& name);
    // A UV sphere: `segments` around Y, `rings` from pole to pole.
    void sphere(const glm::vec3& center, float radius, int segments, int rings);
    // A horizontal rectangle facing +Y, split into `cells` x `cells` quads.
    void plane(const glm::vec3& center, float halfX, float halfZ, int cells);
    // An axis-aligned box with flat faces (separate normals per face).
    void box(const glm::vec3& center, const glm::vec3& halfSize);

    // The OBJ text, naming `mtlFile` in an mtllib line when it is not empty.
    std::string text(const std::string& mtlFile) const;

  private:
    int addPosition(const glm::vec3& p);
    int addNormal(const glm::vec3& n);
    void face(const std::vector<int>& positions, const std::vector<int>& normals);

    std::string body_;
    int positions_ = 0;
    int normals_ = 0;
};

// MTL text for materials, using the PBR extension keys: Pr holds the shininess (the
// convention this project follows), Pm the metalness.
std::string writeMtl(const std::vector<Material>& materials);

}  // namespace shadelab
