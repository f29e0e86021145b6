#include "scene/text_input.hpp"

#include <algorithm>
#include <cerrno>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/errors.hpp"

namespace shadelab {
namespace {

// Closes the descriptor on every way out of readTextFile.
class FileDescriptor {
  public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() {
        if (fd_ >= 0) {
            ::close(fd_);
        }
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }

  private:
    int fd_;
};

[[noreturn]] void throwCannotRead(const std::string& label, int error) {
    if (error == ENOENT) {
        throw UserError(label + ": no such file");
    }
    if (error == EISDIR) {
        throw UserError(label + ": is a directory");
    }
    throw UserError(label + ": cannot be read: " + std::generic_category().message(error));
}

}  // namespace

std::string readTextFile(const std::filesystem::path& path, const std::string& label) {
    // POSIX calls rather than iostreams: they tell us *why* a file cannot be read.
    FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (file.get() < 0) {
        throwCannotRead(label, errno);
    }
    struct stat info {};
    if (::fstat(file.get(), &info) != 0) {
        throwCannotRead(label, errno);
    }
    if (S_ISDIR(info.st_mode)) {
        throw UserError(label + ": is a directory");
    }
    // A device never ends (/dev/zero, /dev/urandom) or waits for a person (a terminal): reading
    // it would exhaust memory or hang. Pipes stay readable, they end when their writer does.
    if (S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)) {
        throw UserError(label + ": is a device, not a file");
    }

    std::string content;
    // st_size is only a hint (pipes and some special files report 0), so read until EOF.
    content.resize(S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) + 1 : 65536);
    std::size_t used = 0;
    for (;;) {
        if (used == content.size()) {
            content.resize(content.size() * 2);
        }
        const ssize_t got = ::read(file.get(), content.data() + used, content.size() - used);
        if (got < 0) {
            if (errno == EINTR) {
                continue;
            }
            throwCannotRead(label, errno);
        }
        if (got == 0) {
            break;
        }
        used += static_cast<std::size_t>(got);
    }
    content.resize(used);
    return content;
}

std::string_view checkTextEncoding(std::string_view raw, const std::string& label) {
    if (raw.size() >= 2 &&
        ((raw[0] == '\xFF' && raw[1] == '\xFE') || (raw[0] == '\xFE' && raw[1] == '\xFF'))) {
        throw UserError(label + ": is UTF-16 text; save it as UTF-8");
    }
    if (raw.size() >= 3 && raw.substr(0, 3) == "\xEF\xBB\xBF") {
        raw.remove_prefix(3);
    }
    // find() is a memchr, much faster than checking every byte in the line scanner, and unlike
    // a bare memchr it is defined for an empty view whose data() is null.
    if (const std::size_t offset = raw.find('\0'); offset != std::string_view::npos) {
        const auto lineEnds = std::count(raw.begin(), raw.begin() + offset, '\n');
        throw UserError(label + ":" + std::to_string(lineEnds + 1) +
                        ": contains a NUL byte; is it a binary file, or UTF-16 text?");
    }
    return raw;
}

}  // namespace shadelab
