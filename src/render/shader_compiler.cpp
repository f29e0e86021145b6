#include "render/shader_compiler.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/optimizer.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>

#include "embedded_shaders.hpp"
#include "util/errors.hpp"

namespace shadelab {

namespace {

// Shader sources are small; a larger file is a mistake (a wrong folder), not a shader.
constexpr std::uintmax_t kMaxSourceBytes = 16u << 20;

std::optional<std::string> readSource(const std::filesystem::path& path, std::string& problem) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
        problem = std::filesystem::exists(path, error) ? "not a regular file" : "no such file";
        return std::nullopt;
    }
    if (std::filesystem::file_size(path, error) > kMaxSourceBytes) {
        problem = "larger than 16 MiB";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) {
        problem = "cannot be read";
        return std::nullopt;
    }
    return text.str();
}

// Resolves #include as glslc does with `-I directory` and records every file asked for.
class FolderIncluder : public glslang::TShader::Includer {
  public:
    FolderIncluder(std::filesystem::path directory, std::vector<std::filesystem::path>& sources)
        : directory_(std::move(directory)), sources_(sources) {}

    IncludeResult* includeLocal(const char* requested, const char* includer, std::size_t) override {
        return find(
            {std::filesystem::path(includer).parent_path() / requested, directory_ / requested});
    }
    IncludeResult* includeSystem(const char* requested, const char*, std::size_t) override {
        return find({directory_ / requested});
    }
    void releaseInclude(IncludeResult* result) override {
        if (result != nullptr) {
            delete static_cast<std::string*>(result->userData);
            delete result;
        }
    }

  private:
    IncludeResult* find(const std::vector<std::filesystem::path>& candidates) {
        std::string problem;
        for (const auto& candidate : candidates) {
            const std::filesystem::path path = candidate.lexically_normal();
            sources_.push_back(path);  // watched even while missing: creating it may fix the error
            if (auto text = readSource(path, problem)) {
                auto* content = new std::string(std::move(*text));
                return new IncludeResult(path.string(), content->data(), content->size(), content);
            }
        }
        return nullptr;  // glslang reports the #include line as an error
    }

    std::filesystem::path directory_;
    std::vector<std::filesystem::path>& sources_;
};

// glslang's log: "ERROR: FILE:LINE: MESSAGE" (or "WARNING: ..."; warnings are errors, as with
// glslc -Werror), then a summary such as "ERROR: 1 compilation errors.  No code generated.".
std::vector<ShaderDiagnostic> parseDiagnostics(const std::string& text, const std::string& file) {
    static const std::regex located(R"(^(?:ERROR|WARNING): (.*):(\d+): (.*)$)");
    static const std::regex unlocated(R"(^(?:ERROR|WARNING): (.*)$)");
    static const std::regex summary(R"(^ERROR: \d+ compilation errors\..*$)");
    std::vector<ShaderDiagnostic> diagnostics;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        std::smatch match;
        if (std::regex_match(line, summary)) {
            continue;
        }
        if (std::regex_match(line, match, located)) {
            diagnostics.push_back({match[1], std::stoi(match[2]), match[3]});
        } else if (std::regex_match(line, match, unlocated)) {
            diagnostics.push_back({file, 0, match[1]});
        } else {
            continue;
        }
        std::string& message = diagnostics.back().message;
        message.erase(message.find_last_not_of(' ') + 1);
        // glslang follows the first error with this line, which names nothing new.
        if (message == "'' : compilation terminated" && diagnostics.size() > 1) {
            diagnostics.pop_back();
        }
    }
    return diagnostics;
}

void initializeGlslang() {
    static const bool initialized = [] {
        glslang::InitializeProcess();
        // Balanced at exit, so glslang's global tables are not reported as leaks.
        std::atexit([] { glslang::FinalizeProcess(); });
        return true;
    }();
    (void)initialized;
}

}  // namespace

std::string ShaderDiagnostic::text() const {
    return file + (line > 0 ? ":" + std::to_string(line) : "") + ": error: " + message;
}

ShaderCompilation compileShader(const std::filesystem::path& directory, shaders::ShaderId id) {
    const shaders::ShaderModuleInfo& info = id.info();
    const std::filesystem::path path = (directory / info.file).lexically_normal();
    ShaderCompilation compilation;
    compilation.sources.push_back(path);
    std::string problem;
    const std::optional<std::string> source = readSource(path, problem);
    if (!source) {
        compilation.errors.push_back({path.string(), 0, problem});
        return compilation;
    }
    initializeGlslang();
    const EShLanguage stage = info.stage == shaders::ShaderStage::Vertex     ? EShLangVertex
                              : info.stage == shaders::ShaderStage::Fragment ? EShLangFragment
                                                                             : EShLangCompute;
    glslang::TShader shader(stage);
    const char* text = source->c_str();
    const int length = int(source->size());
    const std::string name = path.string();
    const char* names = name.c_str();
    shader.setStringsWithLengthsAndNames(&text, &length, &names, 1);
    // glslc enables #include for every shader; so does this preamble, which is a string of
    // its own and leaves the file's line numbers as they are. A variant row's macro is
    // defined there too, as glslc -DNAME does.
    std::string preamble = "#extension GL_GOOGLE_include_directive : enable\n";
    if (!info.define.empty()) {
        preamble += "#define " + std::string(info.define) + "\n";
    }
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    const auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    FolderIncluder includer(directory, compilation.sources);
    glslang::TProgram program;
    bool ok = shader.parse(GetDefaultResources(), 100, false, messages, includer);
    std::string log = shader.getInfoLog();
    if (ok) {
        program.addShader(&shader);
        ok = program.link(messages);
        log += program.getInfoLog();
    }
    compilation.errors = parseDiagnostics(log, name);
    if (!ok && compilation.errors.empty()) {
        compilation.errors.push_back({name, 0, "compilation failed"});
    }
    if (!compilation.errors.empty()) {
        return compilation;
    }
    std::vector<std::uint32_t> spirv;
    glslang::SpvOptions spvOptions;
    spvOptions.disableOptimizer = true;  // optimised below, with glslc -O's passes
    spv::SpvBuildLogger logger;
    glslang::GlslangToSpv(*program.getIntermediate(stage), spirv, &logger, &spvOptions);
    spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_3);
    std::string optimizerErrors;
    optimizer.SetMessageConsumer(
        [&](spv_message_level_t level, const char*, const spv_position_t&, const char* message) {
            if (level <= SPV_MSG_ERROR) {
                optimizerErrors += message;
            }
        });
    // What glslc -O runs: no debug information (glslc without -g), then the performance
    // passes.
    optimizer.RegisterPass(spvtools::CreateStripDebugInfoPass());
    optimizer.RegisterPerformancePasses();
    if (!optimizer.Run(spirv.data(), spirv.size(), &compilation.spirv)) {
        compilation.errors.push_back({name, 0, "SPIR-V optimiser failed: " + optimizerErrors});
        compilation.spirv.clear();
    }
    return compilation;
}

ShaderCode embeddedShaderCode() {
    ShaderCode code;
    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        const auto spirv = shaders::embeddedSpirv({i});
        code[i].assign(spirv.begin(), spirv.end());
    }
    return code;
}

ShaderCode compileShaderDirectory(const std::filesystem::path& directory, ShaderSources* sources) {
    std::error_code error;
    if (!std::filesystem::is_directory(directory, error)) {
        throw UserError("--shader-dir " + directory.string() + ": not a folder");
    }
    ShaderCode code;
    std::vector<ShaderDiagnostic> errors;
    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        ShaderCompilation compilation = compileShader(directory, {i});
        for (ShaderDiagnostic& diagnostic : compilation.errors) {
            // An error in an included file is reported by every module that includes it.
            const auto same = [&](const ShaderDiagnostic& d) {
                return d.text() == diagnostic.text();
            };
            if (std::none_of(errors.begin(), errors.end(), same)) {
                errors.push_back(std::move(diagnostic));
            }
        }
        code[i] = std::move(compilation.spirv);
        if (sources != nullptr) {
            (*sources)[i] = std::move(compilation.sources);
        }
    }
    if (!errors.empty()) {
        std::string message = errors.front().text();
        if (errors.size() > 1) {
            message += " (and " + std::to_string(errors.size() - 1) + " more)";
        }
        throw UserError(message);
    }
    return code;
}

ShaderCode shaderCodeFor(const std::filesystem::path& directory) {
    return directory.empty() ? embeddedShaderCode() : compileShaderDirectory(directory);
}

}  // namespace shadelab
