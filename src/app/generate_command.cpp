#include <cstdio>

#include "app/commands.hpp"
#include "io/replacing_file.hpp"
#include "scene/city_generator.hpp"
#include "scene/materialtest.hpp"
#include "scene/sphere_grid.hpp"
#include "scene/texturetest.hpp"
#include "util/errors.hpp"

namespace shadelab {

namespace {

void writeText(const std::filesystem::path& path, const std::string& text) {
    ReplacingFile out(path);
    out.write(text);
    out.commit();
    std::printf("%s\n", path.string().c_str());
}

void writeModel(const std::filesystem::path& directory, const std::string& name,
                const GeneratedModel& model) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error) {
        throw UserError(directory.string() + ": cannot create folder: " + error.message());
    }
    writeText(directory / (name + ".obj"), model.obj);
    writeText(directory / (name + ".mtl"), model.mtl);
}

}  // namespace

int runGenerateMaterialTest(const std::filesystem::path& directory) {
    writeModel(directory, kMaterialTestName, generateMaterialTest());
    return 0;
}

int runGenerateTextureTest(const std::filesystem::path& directory) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error) {
        throw UserError(directory.string() + ": cannot create folder: " + error.message());
    }
    for (const GeneratedFile& file : generateTextureTest()) {
        ReplacingFile out(directory / file.name);
        out.write(reinterpret_cast<const char*>(file.bytes.data()), file.bytes.size());
        out.commit();
        std::printf("%s\n", (directory / file.name).string().c_str());
    }
    return 0;
}

int runGenerateSpheres(const std::filesystem::path& directory) {
    writeModel(directory, kSphereGridName, generateSphereGrid());
    return 0;
}

int runGenerateCity(const GenerateCityCommand& command) {
    writeModel(command.directory, kCityName, generateCity(command.triangles, command.materials));
    return 0;
}

}  // namespace shadelab
