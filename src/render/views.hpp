#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "render/shading_config.hpp"

namespace shadelab {

// One debug view: what the scene pass writes instead of the final radiance.
struct ViewInfo {
    std::string_view name;  // CLI / title name
    std::uint32_t id;       // SL_VIEW_*
    std::string_view description;
    bool blinnPhong;  // available with the Blinn-Phong model
    bool pbr;         // available with the PBR models
};

const std::vector<ViewInfo>& allViews();
const ViewInfo* findView(std::string_view name);
const ViewInfo& viewInfo(std::uint32_t id);
bool viewAvailable(std::uint32_t id, ShadingModel model);
// The views of `model`, in the order the viewer cycles through them.
std::vector<std::uint32_t> viewsFor(ShadingModel model);

}  // namespace shadelab
