#include "shading/brdf.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "shading/geometry.hpp"
#include "shading/multiscatter.hpp"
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

glm::dvec3 pbrDiffuseBrdf(const MaterialParams& material, const PbrTerms& terms,
                          const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    const Dots dots = dotProducts(n, v, l);
    const glm::dvec3 f0 = baseReflectivity(material.diffuse, material.metalness);
    const TermInputs term{dots, material.shininess, roughnessFromShininess(material.shininess)};
    return rowOf(terms.diffuse)
        .reference({term, material.diffuse, fresnelSchlick(f0, dots.hDotV), material.metalness});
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
    const glm::dvec3 single = d * g / denominator * f;
    return terms.multiscatter ? single + multiScatterBrdf(material, terms, n, v, l) : single;
}

PbrTerms termsOfModel(ShadingModel model, const PbrTerms& chosen) {
    switch (model) {
        case ShadingModel::BlinnPhong:
        case ShadingModel::Pbr:
            return {Ndf::BlinnPhong, Masking::CookTorrance, DiffuseTerm::Lambert};
        case ShadingModel::PbrCustom:
            return chosen;
    }
    throw std::invalid_argument("unknown ShadingModel");
}

glm::dvec3 diffuseBrdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                       const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    if (model == ShadingModel::BlinnPhong) {
        return blinnPhongDiffuseBrdf(material);
    }
    return pbrDiffuseBrdf(material, termsOfModel(model, terms), n, v, l);
}

glm::dvec3 specularBrdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                        const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    if (model == ShadingModel::BlinnPhong) {
        return blinnPhongSpecularBrdf(material, n, v, l);
    }
    return pbrSpecularBrdf(material, termsOfModel(model, terms), n, v, l);
}

glm::dvec3 brdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    return diffuseBrdf(model, material, terms, n, v, l) +
           specularBrdf(model, material, terms, n, v, l);
}

}  // namespace shadelab::reference
