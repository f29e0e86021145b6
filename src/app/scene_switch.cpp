#include "app/scene_switch.hpp"

#include <cstdio>
#include <exception>

#include "app/session.hpp"
#include "render/renderer.hpp"
#include "scene/scene_loader.hpp"
#include "util/printable.hpp"

namespace shadelab {

std::optional<std::string> switchScene(Session& session, Renderer& renderer,
                                       const std::string& path, bool useCache) {
    Scene scene;
    try {
        scene = loadScene(path, {useCache, std::nullopt});
        renderer.setScene(scene);  // may fail (e.g. out of device memory): keeps the old one
    } catch (const std::exception& error) {
        return std::string(error.what());
    }
    for (const auto& warning : scene.warnings) {
        std::fprintf(stderr, "shadelab: warning: %s\n", printableLine(warning).c_str());
    }
    session.replaceScene(std::move(scene));
    return std::nullopt;
}

}  // namespace shadelab
