#include "shading/models.hpp"

#include <stdexcept>

#include "shading/brdf.hpp"
#include "shading/geometry.hpp"
#include "shading/terms.hpp"

namespace shadelab::reference {
namespace {

// The unit vectors of one point lit by one light.
struct LightGeometry {
    glm::dvec3 n;
    glm::dvec3 v;
    glm::dvec3 l;
};

glm::dvec3 viewDirection(const ShadingPoint& point, const SceneLighting& lighting) {
    return safeNormalize(lighting.camera - point.position, point.normal);
}

LightGeometry lightGeometry(const ShadingPoint& point, const glm::dvec3& v,
                            const PointLight& light) {
    return {point.normal, v, safeNormalize(light.position - point.position, point.normal)};
}

// One light's part of L_o, split into its two lobes.
struct LightContribution {
    glm::dvec3 diffuse{0.0};
    glm::dvec3 specular{0.0};
};

LightContribution lightContribution(ShadingModel model, const MaterialParams& material,
                                    const PbrTerms& terms, const LightGeometry& g,
                                    const PointLight& light) {
    const glm::dvec3 irradiance = light.color * positivePart(glm::dot(g.n, g.l));
    return {diffuseBrdf(model, material, terms, g.n, g.v, g.l) * irradiance,
            specularBrdf(model, material, terms, g.n, g.v, g.l) * irradiance};
}

glm::dvec3 ambient(const MaterialParams& material, const SceneLighting& lighting) {
    return lighting.ambient * material.diffuse * material.occlusion;
}

glm::dvec3 scalar(double x) {
    return glm::dvec3(x);
}

bool isPbrOnly(Term which) {
    return which == Term::D || which == Term::F || which == Term::G || which == Term::F0;
}

}  // namespace

glm::dvec3 shade(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                 const ShadingPoint& point, const SceneLighting& lighting) {
    const glm::dvec3 v = viewDirection(point, lighting);
    // Summed in the order term() documents, so one light reproduces the views exactly.
    glm::dvec3 radiance = material.emissive + ambient(material, lighting);
    for (const PointLight& light : lighting.lights) {
        const LightContribution c =
            lightContribution(model, material, terms, lightGeometry(point, v, light), light);
        radiance += c.diffuse;
        radiance += c.specular;
    }
    return radiance;
}

glm::dvec3 term(ShadingModel model, Term which, const MaterialParams& material,
                const PbrTerms& terms, const ShadingPoint& point, const SceneLighting& lighting) {
    if (model == ShadingModel::BlinnPhong && isPbrOnly(which)) {
        throw std::invalid_argument("Blinn-Phong has no D, F, G or F0 term");
    }
    const glm::dvec3 v = viewDirection(point, lighting);
    const glm::dvec3 f0 = baseReflectivity(material.diffuse, material.metalness);
    switch (which) {
        case Term::Ambient:
            return ambient(material, lighting);
        case Term::Emissive:
            return material.emissive;
        case Term::NDotV:
            return scalar(positivePart(glm::dot(point.normal, v)));
        case Term::F0:
            return f0;
        default:
            break;
    }

    // Everything below depends on light 0.
    if (lighting.lights.empty()) {
        return glm::dvec3(0.0);
    }
    const PointLight& light = lighting.lights.front();
    const LightGeometry g = lightGeometry(point, v, light);
    const Dots dots = dotProducts(g.n, g.v, g.l);
    switch (which) {
        case Term::Diffuse:
            return lightContribution(model, material, terms, g, light).diffuse;
        case Term::Specular:
            return lightContribution(model, material, terms, g, light).specular;
        case Term::NDotL:
            return scalar(positivePart(dots.nDotL));
        case Term::NDotH:
            return scalar(positivePart(dots.nDotH));
        case Term::HDotV:
            return scalar(dots.hDotV);
        case Term::D:
            return scalar(ndf(termsOfModel(model, terms).ndf, dots.nDotH, material.shininess));
        case Term::F:
            return fresnelSchlick(f0, dots.hDotV);
        case Term::G:
            return scalar(masking(termsOfModel(model, terms).masking, dots, material.shininess));
        default:
            break;
    }
    throw std::invalid_argument("unknown Term");
}

}  // namespace shadelab::reference
