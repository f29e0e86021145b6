// `shadelab albedo`: directional albedo tables of a shading model, from the double-precision
// reference. Shows where a model reflects more energy than it receives (values above 1).
#include <cstdio>

#include "app/commands.hpp"
#include "shading/albedo.hpp"
#include "shading/conversions.hpp"

namespace shadelab {

int runAlbedo(const AlbedoCommand& command) {
    // The reference reads the model's terms from its own statement of the model.
    const reference::MaterialParams material = reference::toReference(command.material);
    const std::vector<reference::AlbedoSample> table = reference::albedoTable(
        command.model, material, command.terms, command.nDotV, command.shininess);

    if (command.csv) {
        std::printf(
            "shininess,n_dot_v,total_r,total_g,total_b,diffuse_r,diffuse_g,diffuse_b,"
            "specular_r,specular_g,specular_b\n");
        for (const auto& sample : table) {
            const glm::dvec3 total = sample.albedo.total();
            std::printf("%g,%g,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", sample.shininess,
                        sample.nDotV, total.r, total.g, total.b, sample.albedo.diffuse.r,
                        sample.albedo.diffuse.g, sample.albedo.diffuse.b, sample.albedo.specular.r,
                        sample.albedo.specular.g, sample.albedo.specular.b);
        }
        return 0;
    }
    std::printf("directional albedo (mean of R, G, B); rows: shininess, columns: n.v\n");
    std::printf("%10s", "");
    for (const double nDotV : command.nDotV) {
        std::printf(" %7.3f", nDotV);
    }
    std::printf("\n");
    std::size_t index = 0;
    for (const double shininess : command.shininess) {
        std::printf("%10g", shininess);
        for (std::size_t i = 0; i < command.nDotV.size(); ++i, ++index) {
            const glm::dvec3 total = table[index].albedo.total();
            std::printf(" %7.4f", (total.r + total.g + total.b) / 3.0);
        }
        std::printf("\n");
    }
    return 0;
}

}  // namespace shadelab
