// The shader table against the shaders folder, the run-time compiler against the build's
// glslc, and live reloading of a folder of edited shaders.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <spirv-tools/libspirv.hpp>

#include "app/shader_reloader.hpp"
#include "embedded_shaders.hpp"
#include "obj_test_support.hpp"
#include "render/shader_compiler.hpp"
#include "user_error.hpp"

namespace shadelab {
namespace {

using shaders::kShaderModules;
using shaders::shaderId;
using testing_support::makeTempFolder;
using testing_support::userErrorOf;

const std::filesystem::path kShaders = std::filesystem::path(SHADELAB_SOURCE_DIR) / "shaders";

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// A copy of the checkout's shaders to edit.
std::filesystem::path copyOfShaders() {
    const auto folder = makeTempFolder("shaders");
    std::filesystem::copy(kShaders, folder, std::filesystem::copy_options::recursive);
    return folder;
}

// The 1-based number of the line of `text` that starts with `start`.
int lineStarting(const std::string& text, const std::string& start) {
    const std::size_t at = text.find("\n" + start);
    EXPECT_NE(at, std::string::npos) << start;
    return int(std::count(text.begin(), text.begin() + at + 1, '\n')) + 1;
}

// `text` with `line` inserted before its 1-based line `number`.
std::string insertLine(const std::string& text, int number, const std::string& line) {
    std::size_t position = 0;
    for (int i = 1; i < number; ++i) {
        position = text.find('\n', position) + 1;
    }
    return text.substr(0, position) + line + "\n" + text.substr(position);
}

TEST(ShaderTable, ListsEveryShaderOfTheFolderOnce) {
    std::set<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(kShaders)) {
        const std::string extension = entry.path().extension().string();
        if (extension == ".vert" || extension == ".frag" || extension == ".comp") {
            files.insert(entry.path().filename().string());
        }
    }
    std::set<std::string> rows;
    std::set<std::pair<std::string, std::string>> variants;
    for (const auto& row : kShaderModules) {
        // A file has one row per variant (the macro it is compiled with, or none).
        EXPECT_TRUE(variants.insert({std::string(row.file), std::string(row.define)}).second)
            << row.file << " " << row.define << " twice";
        EXPECT_TRUE(row.define.empty() || rows.contains(std::string(row.file)))
            << row.file << ": a variant row needs the plain row above it";
        rows.insert(std::string(row.file));
        // The extension names the stage, but for the models' deferred variants: their .frag
        // compiled as a compute shader.
        const shaders::ShaderStage stage =
            row.define == shaders::kDeferred || row.define == shaders::kDeferredUntextured ||
                    row.define == shaders::kDeferredMsaa ||
                    row.define == shaders::kDeferredMsaaUntextured
                ? shaders::ShaderStage::Compute
            : row.file.ends_with(".vert") ? shaders::ShaderStage::Vertex
            : row.file.ends_with(".frag") ? shaders::ShaderStage::Fragment
                                          : shaders::ShaderStage::Compute;
        EXPECT_EQ(row.stage, stage) << row.file << " " << row.define;
        EXPECT_NE(row.pipelines, 0u) << row.file << " is used by no pipeline";
    }
    EXPECT_EQ(rows, files)
        << "every shaders/*.vert, *.frag and *.comp needs a row in shader_modules.hpp";
}

TEST(ShaderTable, EmbedsTheSpirvOfEachRow) {
    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        const auto spirv = shaders::embeddedSpirv({i});
        ASSERT_GT(spirv.size(), 5u) << kShaderModules[i].file;
        EXPECT_EQ(spirv[0], 0x07230203u) << kShaderModules[i].file << ": not SPIR-V";
    }
}

TEST(ShaderCompiler, CompilesTheCheckoutsShadersToValidSpirv) {
    // The words differ from glslc's (glslang 12 here, glslc's own glslang 11 at build time);
    // tests/gpu/test_runtime_shaders.cpp shows that they render the same images.
    const spvtools::SpirvTools validator(SPV_ENV_VULKAN_1_3);
    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        const ShaderCompilation compilation = compileShader(kShaders, {i});
        ASSERT_TRUE(compilation.ok()) << compilation.errors.front().text();
        ASSERT_GT(compilation.spirv.size(), 5u);
        EXPECT_EQ(compilation.spirv[0], 0x07230203u) << kShaderModules[i].file;
        EXPECT_EQ(compilation.spirv[1], 0x00010600u) << "SPIR-V 1.6, Vulkan 1.3's";
        EXPECT_TRUE(validator.Validate(compilation.spirv)) << kShaderModules[i].file;
    }
}

TEST(ShaderCompiler, ListsTheIncludedFilesAsSources) {
    const ShaderCompilation compilation = compileShader(kShaders, shaderId("PBR.frag"));
    ASSERT_TRUE(compilation.ok());
    const auto has = [&](const std::filesystem::path& path) {
        return std::count(compilation.sources.begin(), compilation.sources.end(),
                          path.lexically_normal()) > 0;
    };
    EXPECT_TRUE(has(kShaders / "PBR.frag"));
    EXPECT_TRUE(has(kShaders / "brdf.glsl"));
    EXPECT_TRUE(has(kShaders / "shared" / "gpu_types.h"));
}

TEST(ShaderCompiler, NamesFileAndLineOfAnError) {
    const auto folder = copyOfShaders();
    const std::string source = readText(folder / "PBR.frag");
    const int line = lineStarting(source, "void shadeFragment()");  // a line outside any function
    writeText(folder / "PBR.frag", insertLine(source, line, "float broken = ;"));
    const ShaderCompilation compilation = compileShader(folder, shaderId("PBR.frag"));
    ASSERT_FALSE(compilation.ok());
    EXPECT_TRUE(compilation.spirv.empty());
    const ShaderDiagnostic& error = compilation.errors.front();
    EXPECT_EQ(error.file, (folder / "PBR.frag").lexically_normal().string());
    EXPECT_EQ(error.line, line);
    EXPECT_EQ(error.text().rfind(error.file + ":" + std::to_string(line) + ": error: ", 0), 0u)
        << error.text();
    // Other modules are unaffected.
    EXPECT_TRUE(compileShader(folder, shaderId("BlinnPhong.frag")).ok());
}

TEST(ShaderCompiler, NamesTheIncludedFileOfAnError) {
    const auto folder = copyOfShaders();
    writeText(folder / "brdf.glsl", insertLine(readText(folder / "brdf.glsl"), 3, "}"));
    const ShaderCompilation compilation = compileShader(folder, shaderId("BlinnPhong.frag"));
    ASSERT_FALSE(compilation.ok());
    EXPECT_EQ(compilation.errors.front().file, (folder / "brdf.glsl").lexically_normal().string());
    EXPECT_EQ(compilation.errors.front().line, 3);
}

TEST(ShaderCompiler, ReportsAMissingIncludeAndAMissingSource) {
    const auto folder = copyOfShaders();
    std::filesystem::remove(folder / "brdf.glsl");
    const ShaderCompilation include = compileShader(folder, shaderId("PBR.frag"));
    ASSERT_FALSE(include.ok());
    // Named where the #include is: that line of that file includes brdf.glsl.
    const ShaderDiagnostic& error = include.errors.front();
    ASSERT_GT(error.line, 0);
    std::istringstream lines(readText(error.file));
    std::string line;
    for (int i = 0; i < error.line; ++i) {
        std::getline(lines, line);
    }
    EXPECT_NE(line.find("#include \"brdf.glsl\""), std::string::npos) << error.text();
    std::filesystem::remove(folder / "output.frag");
    const ShaderCompilation source = compileShader(folder, shaderId("output.frag"));
    ASSERT_FALSE(source.ok());
    EXPECT_EQ(source.errors.front().text(),
              (folder / "output.frag").lexically_normal().string() + ": error: no such file");
}

TEST(ShaderCompiler, AFolderWithAnErrorIsOneUserError) {
    const auto folder = copyOfShaders();
    writeText(folder / "brdf.glsl", insertLine(readText(folder / "brdf.glsl"), 3, "}"));
    const std::string message = userErrorOf([&] { compileShaderDirectory(folder); });
    // Both scene fragment shaders include brdf.glsl: one error, reported once.
    EXPECT_EQ(message, (folder / "brdf.glsl").lexically_normal().string() + ":3: error: " +
                           compileShader(folder, shaderId("PBR.frag")).errors.front().message)
        << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_EQ(userErrorOf([&] { compileShaderDirectory(folder / "missing"); }),
              "--shader-dir " + (folder / "missing").string() + ": not a folder");
}

TEST(ShaderReloader, RecompilesTheModulesOfASavedFile) {
    const auto folder = copyOfShaders();
    ShaderReloader reloader(folder);
    auto now = ShaderReloader::Clock::now();
    EXPECT_FALSE(reloader.poll(now));  // nothing changed
    const auto later = [&] { return now += std::chrono::seconds(1); };

    writeText(folder / "PBR.frag", readText(folder / "PBR.frag") + "// edited\n");
    EXPECT_FALSE(reloader.poll(later()));  // seen; compiled once it has settled
    auto update = reloader.poll(later());
    ASSERT_TRUE(update);
    EXPECT_TRUE(update->errors.empty());
    EXPECT_EQ(update->files, std::vector<std::string>{"PBR.frag"});
    // Every row of the file: the plain one, its constant-texture-index variant, and the
    // deferred path's shaders (compute at one sample, the G-buffer form's fragment shader,
    // compute with MSAA).
    ASSERT_EQ(update->replacements.size(), 7u);
    EXPECT_EQ(update->replacements[0].first, shaderId("PBR.frag"));
    EXPECT_EQ(update->replacements[1].first,
              shaderId("PBR.frag", shaders::kConstantTextureIndices));
    EXPECT_EQ(update->replacements[2].first, shaderId("PBR.frag", shaders::kDeferred));
    EXPECT_EQ(update->replacements[3].first, shaderId("PBR.frag", shaders::kDeferredUntextured));
    EXPECT_EQ(update->replacements[4].first, shaderId("PBR.frag", shaders::kDeferredFragment));
    EXPECT_EQ(update->replacements[5].first, shaderId("PBR.frag", shaders::kDeferredMsaa));
    EXPECT_EQ(update->replacements[6].first,
              shaderId("PBR.frag", shaders::kDeferredMsaaUntextured));
    EXPECT_FALSE(update->replacements[0].second.empty());
    EXPECT_NE(update->replacements[0].second, update->replacements[1].second);
    EXPECT_FALSE(reloader.poll(later()));

    // An included file belongs to every module that includes it.
    writeText(folder / "brdf.glsl", readText(folder / "brdf.glsl") + "// edited\n");
    EXPECT_FALSE(reloader.poll(later()));
    update = reloader.poll(later());
    ASSERT_TRUE(update);
    EXPECT_EQ(update->files, (std::vector<std::string>{
                                 "BlinnPhong.frag", "PBR.frag", "skybox.frag", "visibility.frag",
                                 "environment_prefilter.comp", "albedo_lut.comp"}));
}

TEST(ShaderReloader, KeepsTheLastGoodCodeUntilTheErrorIsFixed) {
    const auto folder = copyOfShaders();
    ShaderReloader reloader(folder);
    auto now = ShaderReloader::Clock::now();
    const auto later = [&] { return now += std::chrono::seconds(1); };
    const std::string good = readText(folder / "PBR.frag");
    const int line = lineStarting(good, "void shadeFragment()");
    writeText(folder / "PBR.frag", insertLine(good, line, "float broken = ;"));
    EXPECT_FALSE(reloader.poll(later()));
    auto update = reloader.poll(later());
    ASSERT_TRUE(update);
    EXPECT_TRUE(update->replacements.empty());
    ASSERT_FALSE(update->errors.empty());
    EXPECT_NE(update->errors.front().find("PBR.frag:" + std::to_string(line) + ": error: "),
              std::string::npos);
    EXPECT_EQ(reloader.errors(), update->errors);

    // Polls are rate-limited: no check before kPollInterval has passed.
    writeText(folder / "PBR.frag", good + "\n");
    EXPECT_FALSE(reloader.poll(now + ShaderReloader::kPollInterval / 2));
    EXPECT_FALSE(reloader.poll(later()));
    update = reloader.poll(later());
    ASSERT_TRUE(update);
    EXPECT_TRUE(update->errors.empty());
    EXPECT_EQ(update->replacements.size(), 7u);  // PBR.frag's rows
    EXPECT_TRUE(reloader.errors().empty());
}

// An editor that writes in place: a check between its writes sees a half-written file, which
// is not compiled (it would show an error that is not there) until a check finds it settled.
TEST(ShaderReloader, WaitsUntilAFileHasStoppedChanging) {
    const auto folder = copyOfShaders();
    ShaderReloader reloader(folder);
    auto now = ShaderReloader::Clock::now();
    const auto later = [&] { return now += std::chrono::seconds(1); };
    const std::string good = readText(folder / "PBR.frag");
    writeText(folder / "PBR.frag", good.substr(0, good.size() / 2));  // the first half
    EXPECT_FALSE(reloader.poll(later()));
    writeText(folder / "PBR.frag", good + "// edited\n");  // the rest
    EXPECT_FALSE(reloader.poll(later()));                  // changed again: still waiting
    const auto update = reloader.poll(later());
    ASSERT_TRUE(update);
    EXPECT_TRUE(update->errors.empty());
    EXPECT_EQ(update->replacements.size(), 7u);
    EXPECT_FALSE(reloader.poll(later()));
}

TEST(ShaderReloader, StartUpErrorsAreAUserError) {
    const auto folder = copyOfShaders();
    writeText(folder / "output.frag", "#version 460\nvoid main() { nonsense }\n");
    const std::string message = userErrorOf([&] { ShaderReloader reloader(folder); });
    EXPECT_EQ(
        message.rfind((folder / "output.frag").lexically_normal().string() + ":2: error: ", 0), 0u)
        << message;
}

}  // namespace
}  // namespace shadelab
