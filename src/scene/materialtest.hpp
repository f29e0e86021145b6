#pragma once

#include <string>

namespace shadelab {

// The built-in material-test scene, in the spirit of the classic materialtest.obj: a grid of
// spheres on a ground plane. Columns run from very low to very high shininess on a log scale,
// rows through three specular ("reflectivity", Ks) levels, first as dielectrics (front half),
// then as metals (back half); every column has its own colour, and one emissive box stands
// beside the grid. Centred on the origin, about 19 x 15 units, below the light at y = 9.3.
struct GeneratedModel {
    std::string obj;
    std::string mtl;
};

inline constexpr const char* kMaterialTestName = "materialtest";

GeneratedModel generateMaterialTest();

}  // namespace shadelab
