#include "shading/brdf.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "shading/geometry.hpp"
#include "shading/terms.hpp"

namespace shadelab::reference {

glm::dvec3 blinnPhongDiffuseBrdf(const MaterialParams& material) {
    return material.diffuse / std::numbers::pi;
}

glm::dvec3 blinnPhongSpecularBrdf(const MaterialParams& material, const glm::dvec3& n,
                                  const glm::dvec3& v, const glm::dvec3& l) {
    const double nDotH = glm::dot(n, halfVector(n, v, l));
    const double alpha = material.shininess;
    return (alpha + 2.0) / 8.0 * std::pow(positivePart(nDotH), alpha) * material.specular;
}

glm::dvec3 blinnPhongBrdf(const MaterialParams& material, const glm::dvec3& n, const glm::dvec3& v,
                          const glm::dvec3& l) {
    return blinnPhongDiffuseBrdf(material) + blinnPhongSpecularBrdf(material, n, v, l);
}

glm::dvec3 pbrDiffuseBrdf(const MaterialParams& material, const PbrTerms& terms,
                          const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    const Dots dots = dotProducts(n, v, l);
    switch (terms.diffuse) {
        case Diffuse::Lambert: {
            const glm::dvec3 f0 = baseReflectivity(material.diffuse, material.metalness);
            return diffuseLambert(material.diffuse, fresnelSchlick(f0, dots.hDotV),
                                  material.metalness);
        }
        case Diffuse::Burley:
            return diffuseBurley(material.diffuse, dots.nDotL, dots.nDotV, dots.lDotH,
                                 roughnessFromShininess(material.shininess), material.metalness);
    }
    throw std::invalid_argument("unknown Diffuse");
}

glm::dvec3 pbrSpecularBrdf(const MaterialParams& material, const PbrTerms& terms,
                           const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    const Dots dots = dotProducts(n, v, l);
    // Testing the product also catches 4 (n.v)(n.l) underflowing to 0 for tiny positive
    // cosines, which would otherwise turn into 0 / 0.
    const double denominator = 4.0 * positivePart(dots.nDotV) * positivePart(dots.nDotL);
    if (!(denominator > 0.0)) {
        return glm::dvec3(0.0);
    }
    const double d = ndf(terms.ndf, dots.nDotH, material.shininess);
    const double g = masking(terms.masking, dots, material.shininess);
    const glm::dvec3 f =
        fresnelSchlick(baseReflectivity(material.diffuse, material.metalness), dots.hDotV);
    return d * g / denominator * f;
}

glm::dvec3 pbrBrdf(const MaterialParams& material, const PbrTerms& terms, const glm::dvec3& n,
                   const glm::dvec3& v, const glm::dvec3& l) {
    return pbrDiffuseBrdf(material, terms, n, v, l) + pbrSpecularBrdf(material, terms, n, v, l);
}

glm::dvec3 diffuseBrdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                       const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    switch (model) {
        case ShadingModel::BlinnPhong:
            return blinnPhongDiffuseBrdf(material);
        case ShadingModel::Pbr:
            return pbrDiffuseBrdf(material, terms, n, v, l);
    }
    throw std::invalid_argument("unknown ShadingModel");
}

glm::dvec3 specularBrdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                        const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    switch (model) {
        case ShadingModel::BlinnPhong:
            return blinnPhongSpecularBrdf(material, n, v, l);
        case ShadingModel::Pbr:
            return pbrSpecularBrdf(material, terms, n, v, l);
    }
    throw std::invalid_argument("unknown ShadingModel");
}

glm::dvec3 brdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    return diffuseBrdf(model, material, terms, n, v, l) +
           specularBrdf(model, material, terms, n, v, l);
}

}  // namespace shadelab::reference
