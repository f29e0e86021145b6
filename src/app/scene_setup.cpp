#include "app/scene_setup.hpp"

#include "scene/materialtest.hpp"
#include "scene/obj_loader.hpp"

namespace shadelab {

Scene loadSceneOrBuiltin(const std::string& path) {
    if (path.empty()) {
        const GeneratedModel model = generateMaterialTest();
        return loadObjFromText(model.obj, model.mtl, kMaterialTestName);
    }
    return loadObjFile(path);
}

}  // namespace shadelab
