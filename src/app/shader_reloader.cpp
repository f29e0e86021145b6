#include "app/shader_reloader.hpp"

#include <algorithm>

#include "util/errors.hpp"

namespace shadelab {

static_assert(shaders::kShaderModuleCount <= 32, "modules are bits of a 32-bit mask");

ShaderReloader::ShaderReloader(std::filesystem::path directory) : directory_(std::move(directory)) {
    // Checks the folder and reports start-up errors exactly as headless rendering does.
    ShaderSources sources;
    initial_ = compileShaderDirectory(directory_, &sources);
    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        watch(sources[i], i);
    }
}

ShaderReloader::FileState ShaderReloader::stateOf(const std::filesystem::path& path) {
    std::error_code error;
    FileState state;
    state.modified = std::filesystem::last_write_time(path, error);
    if (error) {
        return {};
    }
    state.size = std::filesystem::file_size(path, error);
    state.exists = !error;
    return state;
}

void ShaderReloader::watch(const std::vector<std::filesystem::path>& sources,
                           std::uint32_t module) {
    for (const auto& path : sources) {
        auto found = std::find_if(watched_.begin(), watched_.end(),
                                  [&](const Watched& w) { return w.path == path; });
        if (found == watched_.end()) {
            watched_.push_back({path, stateOf(path), 0});
            found = watched_.end() - 1;
        }
        found->modules |= 1u << module;
    }
}

std::optional<ShaderReloader::Update> ShaderReloader::poll(Clock::time_point now) {
    if (now < nextPoll_) {
        return std::nullopt;
    }
    nextPoll_ = now + kPollInterval;
    std::uint32_t changed = 0;
    for (Watched& watched : watched_) {
        const FileState state = stateOf(watched.path);
        if (state != watched.state) {
            watched.state = state;
            changed |= watched.modules;
        }
    }
    if (changed != 0) {
        // Still being written, perhaps: compile at the first check that finds it settled.
        settling_ |= changed;
        return std::nullopt;
    }
    if (settling_ == 0) {
        return std::nullopt;
    }
    pending_ |= settling_;
    settling_ = 0;
    Update update;
    for (std::uint32_t i = 0; i < shaders::kShaderModuleCount; ++i) {
        if ((pending_ & (1u << i)) == 0) {
            continue;
        }
        ShaderCompilation compilation = compileShader(directory_, {i});
        // A new #include joins the watched files; files no longer included stay watched,
        // which costs at most a needless compile.
        watch(compilation.sources, i);
        // A file with variant rows is named once.
        const std::string file(shaders::kShaderModules[i].file);
        if (std::find(update.files.begin(), update.files.end(), file) == update.files.end()) {
            update.files.push_back(file);
        }
        for (const ShaderDiagnostic& diagnostic : compilation.errors) {
            // An error in a shared file is reported by every module that includes it.
            const std::string line = diagnostic.text();
            if (std::find(update.errors.begin(), update.errors.end(), line) ==
                update.errors.end()) {
                update.errors.push_back(line);
            }
        }
        update.replacements.emplace_back(shaders::ShaderId{i}, std::move(compilation.spirv));
    }
    errors_ = update.errors;
    if (!update.errors.empty()) {
        update.replacements.clear();  // the last good code keeps running
    } else {
        pending_ = 0;
    }
    return update;
}

}  // namespace shadelab
