#include "scene/text_input.hpp"

#include <algorithm>
#include <cerrno>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/errors.hpp"
#include "util/hash.hpp"

namespace shadelab {
namespace {

// Closes the descriptor on every way out.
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
    FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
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

// Opens `path` for reading and checks what it is. POSIX calls rather than iostreams: they
// tell us *why* a file cannot be read. Throws UserError for anything but a readable file or
// pipe.
FileDescriptor openChecked(const std::filesystem::path& path, const std::string& label,
                           struct stat& info) {
    FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (file.get() < 0) {
        throwCannotRead(label, errno);
    }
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
    return file;
}

}  // namespace

std::string readTextFile(const std::filesystem::path& path, const std::string& label) {
    struct stat info {};
    const FileDescriptor file = openChecked(path, label, info);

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

FileDigest hashFile(const std::filesystem::path& path, const std::string& label) {
    struct stat info {};
    const FileDescriptor file = openChecked(path, label, info);
    std::vector<char> buffer(1 << 20);
    Hasher hasher;
    FileDigest digest;
    for (;;) {
        const ssize_t got = ::read(file.get(), buffer.data(), buffer.size());
        if (got < 0) {
            if (errno == EINTR) {
                continue;
            }
            throwCannotRead(label, errno);
        }
        if (got == 0) {
            break;
        }
        hasher.update(buffer.data(), static_cast<std::size_t>(got));
        digest.size += static_cast<std::uint64_t>(got);
    }
    digest.hash = hasher.finish();
    return digest;
}

MappedText::MappedText(const std::filesystem::path& path, const std::string& label) {
    struct stat info {};
    const FileDescriptor file = openChecked(path, label, info);
    if (S_ISREG(info.st_mode) && info.st_size > 0) {
        size_ = static_cast<std::size_t>(info.st_size);
        // MAP_POPULATE maps every page now: one pass instead of a fault per 4 KiB page.
        void* mapping =
            ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.get(), 0);
        if (mapping != MAP_FAILED) {
            mapping_ = mapping;
            return;
        }
    }
    size_ = 0;
    fallback_ = readTextFile(path, label);
}

MappedText::~MappedText() {
    if (mapping_ != nullptr) {
        ::munmap(mapping_, size_);
    }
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
