#include "shading/conversions.hpp"

namespace shadelab::reference {

MaterialParams toReference(const Material& material) {
    MaterialParams params;
    params.diffuse = glm::dvec3(material.diffuse);
    params.specular = glm::dvec3(material.specular);
    params.emissive = glm::dvec3(material.emissive);
    params.shininess = material.shininess;
    params.metalness = material.metalness;
    return params;
}

}  // namespace shadelab::reference
