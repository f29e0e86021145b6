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

PbrTerms toReference(shadelab::ShadingModel model, const shadelab::PbrTerms& chosen) {
    const shadelab::PbrTerms terms = effectiveTerms(model, chosen);
    PbrTerms out;
    switch (terms.ndf) {
        case shadelab::Ndf::BlinnPhong:
            out.ndf = Ndf::BlinnPhong;
            break;
        case shadelab::Ndf::Beckmann:
            out.ndf = Ndf::Beckmann;
            break;
        case shadelab::Ndf::Ggx:
            out.ndf = Ndf::Ggx;
            break;
    }
    switch (terms.masking) {
        case shadelab::Masking::CookTorrance:
            out.masking = Masking::CookTorrance;
            break;
        case shadelab::Masking::SmithGgx:
            out.masking = Masking::SmithGgx;
            break;
        case shadelab::Masking::SchlickGgx:
            out.masking = Masking::SchlickGgx;
            break;
    }
    out.diffuse =
        terms.diffuse == shadelab::DiffuseTerm::Burley ? Diffuse::Burley : Diffuse::Lambert;
    return out;
}

ShadingModel toReference(shadelab::ShadingModel model) {
    return model == shadelab::ShadingModel::BlinnPhong ? ShadingModel::BlinnPhong
                                                       : ShadingModel::Pbr;
}

}  // namespace shadelab::reference
