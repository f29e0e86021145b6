#include "app/scene_setup.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "scene/materialtest.hpp"
#include "scene/obj_loader.hpp"
#include "util/errors.hpp"

namespace shadelab {

namespace {

// The loader accepts any coordinate a float holds, but framing, the light rig and the shaders
// work in single precision and square distances (lengths, normalize): beyond about 1e19 those
// overflow, the camera turns NaN and the image comes out silently empty. The camera may stand
// some hundred model sizes away (at a 1 degree field of view), hence the margin.
constexpr float kMaxCoordinate = 1e16f;

void checkCoordinateRange(const Scene& scene, const std::string& label) {
    float reach = 0.0f;
    for (int axis = 0; axis < 3; ++axis) {
        reach =
            std::max({reach, std::abs(scene.bounds.min[axis]), std::abs(scene.bounds.max[axis])});
    }
    if (reach <= kMaxCoordinate) {
        return;
    }
    char number[32];
    const auto end = std::to_chars(number, number + sizeof(number), reach).ptr;
    throw UserError(label + ": coordinates reach " + std::string(number, end) +
                    "; shadelab renders models within 1e16 units of the origin");
}

}  // namespace

Scene loadSceneOrBuiltin(const std::string& path) {
    if (path.empty()) {
        const GeneratedModel model = generateMaterialTest();
        return loadObjFromText(model.obj, model.mtl, kMaterialTestName);
    }
    Scene scene = loadObjFile(path);
    checkCoordinateRange(scene, path);
    return scene;
}

}  // namespace shadelab
