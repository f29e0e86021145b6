#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/shader_compiler.hpp"

namespace shadelab {

// Live shader editing: watches the sources of --shader-dir and compiles again the modules a
// saved file belongs to (its own source, or one it includes).
//
// Watching polls each source's modification time and size, at most every kPollInterval.
// Polling works on every platform the build targets, survives editors that save by writing
// a new file and renaming it over the old one (which ends an inotify watch on the file), and
// costs a few dozen stat() calls a second for the dozen files involved. A changed file is
// compiled once a poll finds it unchanged since the last (kPollInterval later): an editor that
// writes in place is not caught mid-write, at the cost of one interval's latency.
class ShaderReloader {
  public:
    static constexpr auto kPollInterval = std::chrono::milliseconds(200);
    using Clock = std::chrono::steady_clock;

    // Compiles every module from `directory`; throws UserError naming the first error, as
    // compileShaderDirectory() does.
    explicit ShaderReloader(std::filesystem::path directory);

    // The code compiled at start, for the Renderer.
    const ShaderCode& initialCode() const { return initial_; }

    struct Update {
        // Set when every module touched by the changes since the last swap compiled: the
        // renderer replaces all of them together, so that a change to a shared file never
        // runs half old and half new. Empty when there were errors.
        std::vector<std::pair<shaders::ShaderId, std::vector<std::uint32_t>>> replacements;
        std::vector<std::string> errors;  // one line each: FILE:LINE: error: MESSAGE
        std::vector<std::string> files;   // the modules compiled, for messages
    };
    // Checks the sources if kPollInterval has passed since the last check; returns an update
    // when one changed and has stayed unchanged since the previous check. The last good code stays
    // in use while `errors` is not empty.
    std::optional<Update> poll(Clock::time_point now);

    // The errors of the last compile that failed; empty once every module compiles.
    const std::vector<std::string>& errors() const { return errors_; }

  private:
    struct FileState {
        bool exists = false;
        std::filesystem::file_time_type modified{};
        std::uintmax_t size = 0;
        friend bool operator==(const FileState&, const FileState&) = default;
    };
    static FileState stateOf(const std::filesystem::path& path);
    void watch(const std::vector<std::filesystem::path>& sources, std::uint32_t module);

    std::filesystem::path directory_;
    ShaderCode initial_;
    struct Watched {
        std::filesystem::path path;
        FileState state;
        std::uint32_t modules = 0;  // bit i: row i of the shader table reads this file
    };
    std::vector<Watched> watched_;
    std::uint32_t pending_ = 0;   // modules changed since the last swap
    std::uint32_t settling_ = 0;  // modules whose files changed at the last check
    std::vector<std::string> errors_;
    Clock::time_point nextPoll_{};
};

}  // namespace shadelab
