// The shared GPU structs (shaders/shared/gpu_types.h) as the GLSL compiler laid them out in the
// embedded SPIR-V, against the C++ view of the same structs. src/render/gpu_types_layout.cpp
// pins the C++ side at compile time; only this test sees what glslc made of the GLSL side.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "embedded_shaders.hpp"
#include "shared/gpu_types.h"

namespace shadelab::gpu {
namespace {

// What the layout test reads of a SPIR-V module: member offsets of struct types, array
// strides, the variables' bindings and the types they point to.
class SpirvLayout {
  public:
    explicit SpirvLayout(std::span<const std::uint32_t> words) {
        constexpr std::uint32_t kMagic = 0x07230203;
        if (words.size() < 5 || words[0] != kMagic) {
            ADD_FAILURE() << "not a SPIR-V module";
            return;
        }
        for (std::size_t at = 5; at < words.size();) {
            const std::uint32_t opcode = words[at] & 0xffff;
            const std::uint32_t count = words[at] >> 16;
            if (count == 0 || at + count > words.size()) {
                ADD_FAILURE() << "malformed SPIR-V instruction at word " << at;
                return;
            }
            read(opcode, words.subspan(at + 1, count - 1));
            at += count;
        }
    }

    // The struct a (set, binding) block variable holds as its first member: FrameUniforms in
    // `uniform FrameBlock { FrameUniforms frame; }`, or the element struct of an array.
    std::optional<std::uint32_t> blockMemberStruct(std::uint32_t set, std::uint32_t binding,
                                                   bool array) const {
        for (const auto& [variable, pointee] : variables_) {
            if (sets_.count(variable) && sets_.at(variable) == set && bindings_.count(variable) &&
                bindings_.at(variable) == binding) {
                const auto block = structMembers_.find(pointee);
                if (block == structMembers_.end() || block->second.empty()) {
                    return std::nullopt;
                }
                std::uint32_t member = block->second.front();
                if (array) {
                    const auto element = arrays_.find(member);
                    if (element == arrays_.end()) {
                        return std::nullopt;
                    }
                    stride_ = strides_.count(member) ? strides_.at(member) : 0;
                    member = element->second;
                }
                return member;
            }
        }
        return std::nullopt;
    }

    std::vector<std::uint32_t> offsets(std::uint32_t structType) const {
        std::vector<std::uint32_t> result;
        const auto members = offsets_.find(structType);
        if (members != offsets_.end()) {
            for (const auto& [index, offset] : members->second) {
                result.push_back(offset);
            }
        }
        return result;
    }
    std::uint32_t lastStride() const { return stride_; }

    // Member `member` of a struct type: its type, and for an array type its element type and
    // stride.
    std::uint32_t memberType(std::uint32_t structType, std::size_t member) const {
        const auto found = structMembers_.find(structType);
        return found != structMembers_.end() && member < found->second.size()
                   ? found->second[member]
                   : 0;
    }
    std::uint32_t arrayElement(std::uint32_t arrayType) const {
        return arrays_.count(arrayType) ? arrays_.at(arrayType) : 0;
    }
    std::uint32_t arrayStride(std::uint32_t arrayType) const {
        return strides_.count(arrayType) ? strides_.at(arrayType) : 0;
    }

  private:
    void read(std::uint32_t opcode, std::span<const std::uint32_t> operands) {
        constexpr std::uint32_t kOpTypeStruct = 30, kOpTypeArray = 28, kOpTypeRuntimeArray = 29,
                                kOpTypePointer = 32, kOpVariable = 59, kOpDecorate = 71,
                                kOpMemberDecorate = 72;
        constexpr std::uint32_t kArrayStride = 6, kBinding = 33, kDescriptorSet = 34, kOffset = 35;
        switch (opcode) {
            case kOpTypeStruct:
                structMembers_[operands[0]] = {operands.begin() + 1, operands.end()};
                break;
            case kOpTypeArray:  // (its length, an id, is not needed)
            case kOpTypeRuntimeArray:
                arrays_[operands[0]] = operands[1];
                break;
            case kOpTypePointer:
                pointers_[operands[0]] = operands[2];
                break;
            case kOpVariable:
                if (pointers_.count(operands[0])) {
                    variables_[operands[1]] = pointers_.at(operands[0]);
                }
                break;
            case kOpDecorate:
                if (operands[1] == kBinding) {
                    bindings_[operands[0]] = operands[2];
                } else if (operands[1] == kDescriptorSet) {
                    sets_[operands[0]] = operands[2];
                } else if (operands[1] == kArrayStride) {
                    strides_[operands[0]] = operands[2];
                }
                break;
            case kOpMemberDecorate:
                if (operands[2] == kOffset) {
                    offsets_[operands[0]][operands[1]] = operands[3];
                }
                break;
            default:
                break;
        }
    }

    std::map<std::uint32_t, std::vector<std::uint32_t>> structMembers_;
    std::map<std::uint32_t, std::uint32_t> arrays_;     // array type -> element type
    std::map<std::uint32_t, std::uint32_t> pointers_;   // pointer type -> pointee
    std::map<std::uint32_t, std::uint32_t> variables_;  // variable -> pointee type
    std::map<std::uint32_t, std::uint32_t> bindings_, sets_, strides_;
    std::map<std::uint32_t, std::map<std::uint32_t, std::uint32_t>> offsets_;
    mutable std::uint32_t stride_ = 0;
};

std::vector<std::uint32_t> cppFrameUniforms() {
    return {offsetof(FrameUniforms, viewProjection),
            offsetof(FrameUniforms, cameraPosition),
            offsetof(FrameUniforms, ambient),
            offsetof(FrameUniforms, lightCount),
            offsetof(FrameUniforms, reserved0),
            offsetof(FrameUniforms, reserved1),
            offsetof(FrameUniforms, reserved2),
            offsetof(FrameUniforms, viewport),
            offsetof(FrameUniforms, inverseViewProjection),
            offsetof(FrameUniforms, environment)};
}

TEST(GpuLayout, GlslFrameUniformsMatchTheCppStruct) {
    for (const auto& [name, spirv] :
         {std::pair{"PBR.frag", shaders::embeddedSpirv(shaders::shaderId("PBR.frag"))},
          std::pair{"BlinnPhong.frag",
                    shaders::embeddedSpirv(shaders::shaderId("BlinnPhong.frag"))}}) {
        const SpirvLayout layout(spirv);
        const auto frame = layout.blockMemberStruct(0, SL_BINDING_FRAME, false);
        ASSERT_TRUE(frame) << name << ": no FrameUniforms block at binding " << SL_BINDING_FRAME;
        EXPECT_EQ(layout.offsets(*frame), cppFrameUniforms()) << name;
    }
}

std::vector<std::uint32_t> cppGpuMaterial() {
    return {offsetof(GpuMaterial, diffuse),     offsetof(GpuMaterial, specular),
            offsetof(GpuMaterial, emissive),    offsetof(GpuMaterial, shininess),
            offsetof(GpuMaterial, metalness),   offsetof(GpuMaterial, roughnessFactor),
            offsetof(GpuMaterial, normalScale), offsetof(GpuMaterial, occlusionStrength),
            offsetof(GpuMaterial, alphaCutoff), offsetof(GpuMaterial, alphaMode),
            offsetof(GpuMaterial, doubleSided), offsetof(GpuMaterial, slots),
            offsetof(GpuMaterial, padding)};
}

// The GpuMaterial struct type `material` of `layout`, all the way down: its members' offsets,
// the texture slots' array stride and members, and the padding's stride.
void expectCppGpuMaterial(const SpirvLayout& layout, std::uint32_t material) {
    EXPECT_EQ(layout.offsets(material), cppGpuMaterial());
    const std::uint32_t slots = layout.memberType(material, 11);
    EXPECT_EQ(layout.arrayStride(slots), sizeof(GpuTextureSlot));
    EXPECT_EQ(
        layout.offsets(layout.arrayElement(slots)),
        (std::vector<std::uint32_t>{offsetof(GpuTextureSlot, info), offsetof(GpuTextureSlot, u),
                                    offsetof(GpuTextureSlot, v)}));
    EXPECT_EQ(layout.arrayStride(layout.memberType(material, 12)), sizeof(vec4));
}

TEST(GpuLayout, GlslLightAndMaterialStructsMatchTheCppStructs) {
    const SpirvLayout layout(shaders::embeddedSpirv(shaders::shaderId("PBR.frag")));
    const auto light = layout.blockMemberStruct(0, SL_BINDING_LIGHTS, true);
    ASSERT_TRUE(light) << "no GpuLight[] at binding " << SL_BINDING_LIGHTS;
    EXPECT_EQ(layout.lastStride(), sizeof(GpuLight));
    EXPECT_EQ(layout.offsets(*light), (std::vector<std::uint32_t>{offsetof(GpuLight, position),
                                                                  offsetof(GpuLight, color)}));
    // The deferred pass indexes every material per pixel.
    const SpirvLayout deferred(
        shaders::embeddedSpirv(shaders::shaderId("PBR.frag", shaders::kDeferred)));
    const auto material = deferred.blockMemberStruct(0, SL_BINDING_MATERIALS, true);
    ASSERT_TRUE(material) << "no GpuMaterial[] at binding " << SL_BINDING_MATERIALS;
    EXPECT_EQ(deferred.lastStride(), sizeof(GpuMaterial));
    expectCppGpuMaterial(deferred, *material);
    EXPECT_EQ(sizeof(GpuTextureSlot), 48u);
    EXPECT_EQ(sizeof(GpuMaterial), std::size_t(SL_MATERIAL_STRIDE));
}

TEST(GpuLayout, TheDrawMaterialUniformBlockIsTheStorageStructAtEachElement) {
    // The forward pass reads the draw's material as a uniform block bound at
    // materialIndex * SL_MATERIAL_STRIDE in the same buffer: std140 must give the struct
    // std430's offsets, and the stride must be one every device may bind at.
    const SpirvLayout layout(shaders::embeddedSpirv(shaders::shaderId("PBR.frag")));
    const auto material = layout.blockMemberStruct(0, SL_BINDING_DRAW_MATERIAL, false);
    ASSERT_TRUE(material) << "no GpuMaterial block at binding " << SL_BINDING_DRAW_MATERIAL;
    expectCppGpuMaterial(layout, *material);
    EXPECT_EQ(SL_MATERIAL_STRIDE % 256, 0);
}

}  // namespace
}  // namespace shadelab::gpu
