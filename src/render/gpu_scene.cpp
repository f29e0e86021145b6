#include "render/gpu_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "shared/gpu_types.h"
#include "util/errors.hpp"
#include "vk/barriers.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"

namespace shadelab {

namespace {

gpu::GpuTextureSlot toGpu(const TextureSlot& slot, const std::vector<std::uint32_t>& textures) {
    gpu::GpuTextureSlot out{};
    out.info = glm::uvec4(SL_NO_TEXTURE, 0, 0, 0);
    if (slot.present() && std::size_t(slot.texture) < textures.size()) {
        out.info =
            glm::uvec4(textures[std::size_t(slot.texture)], std::min(slot.channel, 3u), 0, 0);
    }
    // offset + R S uv (README, "Textures"): the rows of the 2x3 affine map.
    const float c = std::cos(slot.rotation);
    const float s = std::sin(slot.rotation);
    out.u = glm::vec4(c * slot.scale.x, s * slot.scale.y, slot.offset.x, 0.0f);
    out.v = glm::vec4(-s * slot.scale.x, c * slot.scale.y, slot.offset.y, 0.0f);
    return out;
}

std::uint32_t alphaModeCode(AlphaMode mode) {
    switch (mode) {
        case AlphaMode::Opaque:
            return SL_ALPHA_OPAQUE;
        case AlphaMode::Mask:
            return SL_ALPHA_MASK;
        case AlphaMode::Blend:
            return SL_ALPHA_BLEND;
    }
    return SL_ALPHA_OPAQUE;
}

}  // namespace

gpu::GpuMaterial toGpu(const Material& material, const std::vector<std::uint32_t>& textures) {
    gpu::GpuMaterial out{};
    out.diffuse = glm::vec4(material.diffuse, material.opacity);
    out.specular = glm::vec4(material.specular, 1.0f);
    out.emissive = glm::vec4(material.emissive, 1.0f);
    out.shininess = material.shininess;
    out.metalness = material.metalness;
    out.roughnessFactor = material.roughnessFactor;
    out.normalScale = material.normalScale;
    out.occlusionStrength = material.occlusionStrength;
    out.alphaCutoff = material.alphaCutoff;
    out.alphaMode = alphaModeCode(material.alphaMode);
    out.doubleSided = material.doubleSided ? 1u : 0u;
    const TextureSlot* slots[SL_SLOT_COUNT] = {};
    slots[SL_SLOT_BASE_COLOR] = &material.baseColor;
    slots[SL_SLOT_SPECULAR] = &material.specularMap;
    slots[SL_SLOT_EMISSIVE] = &material.emissiveMap;
    slots[SL_SLOT_ROUGHNESS] = &material.roughnessMap;
    slots[SL_SLOT_METALNESS] = &material.metalnessMap;
    slots[SL_SLOT_NORMAL] = &material.normalMap;
    slots[SL_SLOT_OCCLUSION] = &material.occlusionMap;
    slots[SL_SLOT_OPACITY] = &material.opacityMap;
    for (int i = 0; i < SL_SLOT_COUNT; ++i) {
        out.slots[i] = toGpu(*slots[i], textures);
    }
    return out;
}

void checkMaterialCount(const std::string& sceneName, std::size_t materialCount,
                        std::uint64_t maxStorageBufferRange) {
    const std::uint64_t materialLimit =
        std::min<std::uint64_t>(maxStorageBufferRange, std::numeric_limits<std::uint32_t>::max()) /
        sizeof(gpu::GpuMaterial);
    if (materialCount > materialLimit) {
        throw UserError(sceneName + ": " + std::to_string(materialCount) +
                        " materials, more than the " + std::to_string(materialLimit) +
                        " the device can bind");
    }
}

GpuScene uploadScene(const vk::Context& context, const Scene& scene,
                     const TextureCapacity& capacity) {
    if (scene.triangleCount() == 0 || scene.materials.empty()) {
        throw UserError(scene.name + ": nothing to render");
    }
    checkMaterialCount(scene.name, scene.materials.size(),
                       context.info().limits.maxStorageBufferRange);
    GpuScene gpuScene;
    gpuScene.textures = uploadTextures(context, scene, capacity);
    std::vector<gpu::GpuMaterial> materials;
    materials.reserve(scene.materials.size());
    for (const auto& material : scene.materials) {
        materials.push_back(toGpu(material, gpuScene.textures.textures));
        GpuScene::DrawState& state =
            gpuScene.materialStates.emplace_back(material.alphaMode, material.doubleSided);
        std::array<std::uint32_t, SL_SLOT_COUNT>& slotTextures =
            gpuScene.materialTextures.emplace_back();
        for (std::size_t slot = 0; slot < SL_SLOT_COUNT; ++slot) {
            slotTextures[slot] = materials.back().slots[slot].info.x;
            if (slotTextures[slot] != SL_NO_TEXTURE) {
                state.textureSlots |= 1u << slot;
            }
        }
    }
    const VkDeviceSize vertexBytes = scene.vertices.size() * sizeof(Vertex);
    const VkDeviceSize indexBytes = scene.indices.size() * sizeof(std::uint32_t);
    const VkDeviceSize materialBytes = materials.size() * sizeof(gpu::GpuMaterial);
    std::vector<std::uint32_t> triangleMaterials(scene.indices.size() / 3, 0);
    for (const DrawRange& draw : scene.draws) {
        std::fill_n(triangleMaterials.begin() + draw.firstIndex / 3, draw.indexCount / 3,
                    draw.materialIndex);
    }
    const VkDeviceSize triangleMaterialBytes = triangleMaterials.size() * sizeof(std::uint32_t);

    // Storage too: the deferred path's compute pass reads the triangles it interpolates.
    gpuScene.vertices =
        vk::createBuffer(context, vertexBytes,
                         VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::MemoryUse::DeviceLocal, scene.name + " vertices");
    gpuScene.indices =
        vk::createBuffer(context, indexBytes,
                         VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::MemoryUse::DeviceLocal, scene.name + " indices");
    // Uniform too: the graphics passes bind each draw's material as a uniform buffer.
    gpuScene.materials =
        // At least SL_MAX_UNIFORM_MATERIALS materials long: the fragment-stage deferred
        // shading binds the whole uniform array its shader declares.
        vk::createBuffer(context,
                         std::max<VkDeviceSize>(
                             materialBytes, SL_MAX_UNIFORM_MATERIALS * sizeof(gpu::GpuMaterial)),
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::MemoryUse::DeviceLocal, scene.name + " materials");
    gpuScene.triangleMaterials =
        vk::createBuffer(context, triangleMaterialBytes,
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::MemoryUse::DeviceLocal, scene.name + " triangle materials");
    gpuScene.draws = scene.draws;
    for (const DrawRange& draw : scene.draws) {
        Bounds bounds{glm::vec3(std::numeric_limits<float>::max()),
                      glm::vec3(std::numeric_limits<float>::lowest())};
        for (std::uint32_t i = draw.firstIndex; i < draw.firstIndex + draw.indexCount; ++i) {
            const glm::vec3& p = scene.vertices[scene.indices[i]].position;
            bounds.min = glm::min(bounds.min, p);
            bounds.max = glm::max(bounds.max, p);
        }
        gpuScene.drawBounds.push_back(bounds);
    }
    gpuScene.materialCount = static_cast<std::uint32_t>(materials.size());
    gpuScene.triangleCount = scene.triangleCount();

    // One staging buffer holds all four arrays back to back.
    const VkDeviceSize materialOffset = vertexBytes + indexBytes;
    const VkDeviceSize triangleMaterialOffset = materialOffset + materialBytes;
    const vk::Buffer staging = vk::createBuffer(
        context, triangleMaterialOffset + triangleMaterialBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
        vk::MemoryUse::HostUpload, scene.name + " staging");
    auto* bytes = static_cast<std::byte*>(staging.mapped);
    std::memcpy(bytes, scene.vertices.data(), vertexBytes);
    std::memcpy(bytes + vertexBytes, scene.indices.data(), indexBytes);
    std::memcpy(bytes + materialOffset, materials.data(), materialBytes);
    std::memcpy(bytes + triangleMaterialOffset, triangleMaterials.data(), triangleMaterialBytes);

    vk::submitAndWait(context, [&](VkCommandBuffer commands) {
        const VkBufferCopy vertexCopy{0, 0, vertexBytes};
        const VkBufferCopy indexCopy{vertexBytes, 0, indexBytes};
        const VkBufferCopy materialCopy{materialOffset, 0, materialBytes};
        const VkBufferCopy triangleMaterialCopy{triangleMaterialOffset, 0, triangleMaterialBytes};
        vkCmdCopyBuffer(commands, staging.get(), gpuScene.vertices.get(), 1, &vertexCopy);
        vkCmdCopyBuffer(commands, staging.get(), gpuScene.indices.get(), 1, &indexCopy);
        vkCmdCopyBuffer(commands, staging.get(), gpuScene.materials.get(), 1, &materialCopy);
        vkCmdCopyBuffer(commands, staging.get(), gpuScene.triangleMaterials.get(), 1,
                        &triangleMaterialCopy);
        // The copies must land before any later submission reads the buffers as vertex,
        // index or storage data; a barrier here orders them for all later commands.
        // The deferred path's compute pass reads all four as storage buffers; the graphics
        // passes read the materials as uniform buffers.
        constexpr VkPipelineStageFlags2 kShaders =
            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
        vk::barrier(
            commands, {},
            {{gpuScene.vertices.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
              VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT},
             {gpuScene.indices.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
              VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT},
             {gpuScene.materials.get(), VK_PIPELINE_STAGE_2_COPY_BIT,
              VK_ACCESS_2_TRANSFER_WRITE_BIT, kShaders,
              VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT},
             {gpuScene.triangleMaterials.get(), VK_PIPELINE_STAGE_2_COPY_BIT,
              VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_STORAGE_READ_BIT}});
    });
    return gpuScene;
}

}  // namespace shadelab
