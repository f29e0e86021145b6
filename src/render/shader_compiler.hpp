#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "shader_modules.hpp"

namespace shadelab {

// One compile error, as "FILE:LINE: error: MESSAGE" (LINE omitted where the compiler names
// none, such as an unreadable file).
struct ShaderDiagnostic {
    std::string file;
    int line = 0;
    std::string message;
    std::string text() const;
};

// What compiling one module of the shader table from a folder produced.
struct ShaderCompilation {
    std::vector<std::uint32_t> spirv;  // empty when `errors` is not
    std::vector<ShaderDiagnostic> errors;
    // The module's source and every file it included (or tried to), as the compiler found
    // them: what a change to must recompile this module.
    std::vector<std::filesystem::path> sources;
    bool ok() const { return errors.empty(); }
};

// Compiles `directory`/FILE of row `id` with the build's glslc settings
// (cmake/Shaders.cmake): GLSL for Vulkan 1.3, warnings as errors, optimised for performance;
// `#include "x"` is looked up beside the including file, then in `directory`, and
// `#include <x>` in `directory`, as glslc's `-I shaders` does.
ShaderCompilation compileShader(const std::filesystem::path& directory, shaders::ShaderId id);

// The SPIR-V of every row of the shader table, in table order.
using ShaderCode = std::array<std::vector<std::uint32_t>, shaders::kShaderModuleCount>;

// The SPIR-V embedded at build time.
ShaderCode embeddedShaderCode();

// The files each module read (ShaderCompilation::sources), in table order.
using ShaderSources = std::array<std::vector<std::filesystem::path>, shaders::kShaderModuleCount>;

// Every module compiled from `directory` (see compileShader); `sources`, if given, receives the
// files each read. Throws UserError naming the first error as FILE:LINE: MESSAGE (and how many
// more there are).
ShaderCode compileShaderDirectory(const std::filesystem::path& directory,
                                  ShaderSources* sources = nullptr);

// compileShaderDirectory(directory), or the embedded code when `directory` is empty.
ShaderCode shaderCodeFor(const std::filesystem::path& directory);

}  // namespace shadelab
