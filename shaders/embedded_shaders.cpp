// Embeds the SPIR-V that glslc wrote as C initializer lists (-mfmt=c) at build time.
#include "embedded_shaders.hpp"

namespace shadelab::shaders {

namespace {
const std::uint32_t kBlinnPhongVert[] =
#include "BlinnPhong.vert.spv.inc"
    ;
const std::uint32_t kBlinnPhongFrag[] =
#include "BlinnPhong.frag.spv.inc"
    ;
const std::uint32_t kPbrVert[] =
#include "PBR.vert.spv.inc"
    ;
const std::uint32_t kPbrFrag[] =
#include "PBR.frag.spv.inc"
    ;
const std::uint32_t kFullscreenVert[] =
#include "fullscreen.vert.spv.inc"
    ;
const std::uint32_t kOutputFrag[] =
#include "output.frag.spv.inc"
    ;
const std::uint32_t kLightMarkerVert[] =
#include "light_marker.vert.spv.inc"
    ;
const std::uint32_t kLightMarkerFrag[] =
#include "light_marker.frag.spv.inc"
    ;
const std::uint32_t kSkyboxFrag[] =
#include "skybox.frag.spv.inc"
    ;
const std::uint32_t kEnvironmentPrefilterComp[] =
#include "environment_prefilter.comp.spv.inc"
    ;
const std::uint32_t kEnvironmentIrradianceComp[] =
#include "environment_irradiance.comp.spv.inc"
    ;
const std::uint32_t kAlbedoLutComp[] =
#include "albedo_lut.comp.spv.inc"
    ;
}  // namespace

std::span<const std::uint32_t> blinnPhongVert() {
    return kBlinnPhongVert;
}
std::span<const std::uint32_t> blinnPhongFrag() {
    return kBlinnPhongFrag;
}
std::span<const std::uint32_t> pbrVert() {
    return kPbrVert;
}
std::span<const std::uint32_t> pbrFrag() {
    return kPbrFrag;
}
std::span<const std::uint32_t> fullscreenVert() {
    return kFullscreenVert;
}
std::span<const std::uint32_t> outputFrag() {
    return kOutputFrag;
}
std::span<const std::uint32_t> lightMarkerVert() {
    return kLightMarkerVert;
}
std::span<const std::uint32_t> lightMarkerFrag() {
    return kLightMarkerFrag;
}

std::span<const std::uint32_t> skyboxFrag() {
    return kSkyboxFrag;
}
std::span<const std::uint32_t> environmentPrefilterComp() {
    return kEnvironmentPrefilterComp;
}
std::span<const std::uint32_t> environmentIrradianceComp() {
    return kEnvironmentIrradianceComp;
}
std::span<const std::uint32_t> albedoLutComp() {
    return kAlbedoLutComp;
}

}  // namespace shadelab::shaders
