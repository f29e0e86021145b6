#pragma once

#include <vector>

#include <glm/glm.hpp>

// Inputs of the CPU reference shading models. Everything is double precision and in world
// space; the GPU shaders are compared against this reference pixel by pixel.
namespace shadelab::reference {

// Material as the shading models read it (MTL Kd, Ks, Ke, Pr, Pm; see shadelab::Material).
struct MaterialParams {
    glm::dvec3 diffuse{0.8};    // c_diff (Blinn-Phong) / c_mat (PBR)
    glm::dvec3 specular{0.04};  // c_spec, Blinn-Phong only
    glm::dvec3 emissive{0.0};   // c_emit
    double shininess = 32.0;    // alpha_p >= 0
    double metalness = 0.0;     // M in [0, 1], PBR only
    double occlusion = 1.0;     // ambient occlusion factor: multiplies the ambient term
};

// A point light without distance falloff: it adds c_light * (n.l)+ * f_r.
struct PointLight {
    glm::dvec3 position{0.0};
    glm::dvec3 color{0.0};  // c_light
};

struct ShadingPoint {
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};  // unit length
};

struct SceneLighting {
    glm::dvec3 camera{0.0};
    glm::dvec3 ambient{0.0};  // c_ambient
    std::vector<PointLight> lights;
};

}  // namespace shadelab::reference
