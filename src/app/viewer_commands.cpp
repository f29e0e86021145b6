#include "app/viewer_commands.hpp"

#include <cerrno>

#include "util/errors.hpp"

#if !defined(_WIN32)
#include <poll.h>
#include <unistd.h>
#endif

namespace shadelab {

ViewerCommands::ViewerCommands(bool enabled) : open_(enabled) {
#if defined(_WIN32)
    if (enabled) {
        throw UserError("--stdin-commands is not supported on Windows");
    }
#endif
}

std::vector<std::string> ViewerCommands::poll() {
    std::vector<std::string> lines;
#if !defined(_WIN32)
    // At most a few reads a frame: poll() with no timeout says whether read() can return at
    // once; the descriptor itself stays blocking (it may be the terminal of the shell).
    for (int reads = 0; open_ && reads < 16; ++reads) {
        pollfd input{STDIN_FILENO, POLLIN, 0};
        const int ready = ::poll(&input, 1, 0);
        if (ready < 0 && errno == EINTR) {
            continue;
        }
        if (ready <= 0 || (input.revents & (POLLIN | POLLHUP)) == 0) {
            break;
        }
        char buffer[4096];
        const ssize_t got = ::read(STDIN_FILENO, buffer, sizeof(buffer));
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            open_ = false;  // the end of the input (or an error): no more commands
            break;
        }
        pending_.append(buffer, std::size_t(got));
    }
#endif
    std::size_t start = 0;
    for (std::size_t end; (end = pending_.find('\n', start)) != std::string::npos;
         start = end + 1) {
        std::string line = pending_.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        if (!line.empty()) {
            lines.push_back(std::move(line));
        }
    }
    pending_.erase(0, start);
    return lines;
}

}  // namespace shadelab
