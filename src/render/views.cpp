#include "render/views.hpp"

#include <stdexcept>

#include "shared/gpu_types.h"

namespace shadelab {

const std::vector<ViewInfo>& allViews() {
    static const std::vector<ViewInfo> views = {
        {"final", SL_VIEW_FINAL, "shaded radiance L_o, all active lights", true, true},
        {"normal", SL_VIEW_NORMAL, "unit shading normal n, after normal mapping (red = x)", true,
         true},
        {"geometric-normal", SL_VIEW_GEOMETRIC_NORMAL,
         "unit interpolated vertex normal, before normal mapping", true, true},
        {"tangent", SL_VIEW_TANGENT, "unit tangent T of the normal-mapping frame", true, true},
        {"bitangent", SL_VIEW_BITANGENT, "unit bitangent B (the normal map's +y)", true, true},
        {"uv", SL_VIEW_UV, "texture coordinate (u, v, 0)", true, true},
        {"view-dir", SL_VIEW_VIEW_DIR, "unit direction v towards the camera", true, true},
        {"light-dir", SL_VIEW_LIGHT_DIR, "unit direction l towards light 0", true, true},
        {"half-dir", SL_VIEW_HALF_DIR, "unit half vector h of l and v (light 0)", true, true},
        {"position", SL_VIEW_POSITION, "world-space position", true, true},
        {"ambient", SL_VIEW_AMBIENT, "ambient term c_ambient * c_diff * occlusion", true, true},
        {"emissive", SL_VIEW_EMISSIVE, "emission c_emit (emissive map applied)", true, true},
        {"base-color", SL_VIEW_BASE_COLOR,
         "c_diff / c_mat: factor x base-colour map x vertex colour", true, true},
        {"metalness", SL_VIEW_METALNESS, "metalness M (map applied)", true, true},
        {"roughness", SL_VIEW_ROUGHNESS, "roughness a = sqrt(2 / (alpha_p + 2))", true, true},
        {"shininess", SL_VIEW_SHININESS, "shininess alpha_p (roughness map applied)", true, true},
        {"occlusion", SL_VIEW_OCCLUSION, "ambient occlusion factor 1 + strength (texel - 1)", true,
         true},
        {"alpha", SL_VIEW_ALPHA, "opacity (factor x base-colour alpha x opacity map)", true, true},
        {"diffuse", SL_VIEW_DIFFUSE, "diffuse part of light 0's contribution", true, true},
        {"specular", SL_VIEW_SPECULAR, "specular part of light 0's contribution", true, true},
        {"n-dot-l", SL_VIEW_N_DOT_L, "(n.l)+ for light 0", true, true},
        {"n-dot-h", SL_VIEW_N_DOT_H, "(n.h)+ for light 0", true, true},
        {"n-dot-v", SL_VIEW_N_DOT_V, "(n.v)+", true, true},
        {"h-dot-v", SL_VIEW_H_DOT_V, "h.v for light 0", true, true},
        {"D", SL_VIEW_D, "normal distribution D(h) for light 0", false, true},
        {"F", SL_VIEW_F, "Fresnel F (Schlick) for light 0", false, true},
        {"G", SL_VIEW_G, "masking G(l, v) for light 0", false, true},
        {"F0", SL_VIEW_F0, "base reflectivity F0", false, true},
    };
    return views;
}

const ViewInfo* findView(std::string_view name) {
    for (const auto& view : allViews()) {
        if (view.name == name) {
            return &view;
        }
    }
    return nullptr;
}

const ViewInfo& viewInfo(std::uint32_t id) {
    for (const auto& view : allViews()) {
        if (view.id == id) {
            return view;
        }
    }
    throw std::out_of_range("unknown view id");
}

bool viewAvailable(std::uint32_t id, ShadingModel model) {
    const ViewInfo& view = viewInfo(id);
    return model == ShadingModel::BlinnPhong ? view.blinnPhong : view.pbr;
}

std::vector<std::uint32_t> viewsFor(ShadingModel model) {
    std::vector<std::uint32_t> ids;
    for (const auto& view : allViews()) {
        if (viewAvailable(view.id, model)) {
            ids.push_back(view.id);
        }
    }
    return ids;
}

}  // namespace shadelab
