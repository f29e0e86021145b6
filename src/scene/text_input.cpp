#include "scene/text_input.hpp"

#include <algorithm>
#include <cerrno>
#include <system_error>
#include <vector>

#include "io/file_descriptor.hpp"
#include "util/errors.hpp"
#include "util/hash.hpp"

#if !defined(_WIN32)
#include <sys/mman.h>
#endif

namespace shadelab {
namespace {

[[noreturn]] void throwCannotRead(const std::string& label, int error) {
    if (error == ENOENT) {
        throw UserError(label + ": no such file");
    }
    if (error == EISDIR) {
        throw UserError(label + ": is a directory");
    }
    throw UserError(label + ": cannot be read: " + errnoMessage(error));
}

// Opens `path` for reading and checks what it is. Throws UserError for anything but a readable
// file or pipe.
FileDescriptor openChecked(const std::filesystem::path& path, const std::string& label,
                           FileKind& kind) {
    FileDescriptor file = FileDescriptor::openForReading(path);
    if (!file.valid()) {
        const int error = errno;
        // Windows refuses to open a folder at all (EACCES); say what it is instead.
        std::error_code ignored;
        if (std::filesystem::is_directory(path, ignored)) {
            throw UserError(label + ": is a directory");
        }
        throwCannotRead(label, error);
    }
    if (!file.kind(kind)) {
        throwCannotRead(label, errno);
    }
    if (kind.directory) {
        throw UserError(label + ": is a directory");
    }
    // A device never ends (/dev/zero, /dev/urandom) or waits for a person (a terminal): reading
    // it would exhaust memory or hang. Pipes stay readable, they end when their writer does.
    if (kind.device) {
        throw UserError(label + ": is a device, not a file");
    }
    return file;
}

}  // namespace

std::string readTextFile(const std::filesystem::path& path, const std::string& label) {
    FileKind kind;
    const FileDescriptor file = openChecked(path, label, kind);

    std::string content;
    // The size is only a hint (pipes and some special files report 0), so read until EOF.
    content.resize(kind.regular ? static_cast<std::size_t>(kind.size) + 1 : 65536);
    std::size_t used = 0;
    for (;;) {
        if (used == content.size()) {
            content.resize(content.size() * 2);
        }
        const long long got = file.read(content.data() + used, content.size() - used);
        if (got < 0) {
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
    FileKind kind;
    const FileDescriptor file = openChecked(path, label, kind);
    std::vector<char> buffer(1 << 20);
    Hasher hasher;
    FileDigest digest;
    for (;;) {
        const long long got = file.read(buffer.data(), buffer.size());
        if (got < 0) {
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
#if !defined(_WIN32)
    FileKind kind;
    const FileDescriptor file = openChecked(path, label, kind);
    if (kind.regular && kind.size > 0) {
        size_ = static_cast<std::size_t>(kind.size);
        // MAP_POPULATE maps every page now: one pass instead of a fault per 4 KiB page.
        void* mapping =
            ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.get(), 0);
        if (mapping != MAP_FAILED) {
            mapping_ = mapping;
            return;
        }
    }
    size_ = 0;
#endif
    // Pipes and special files are read into memory, and so is every file on Windows, which has
    // no mmap (CreateFileMapping would save a copy, in a code path no test here could run).
    fallback_ = readTextFile(path, label);
}

MappedText::~MappedText() {
#if !defined(_WIN32)
    if (mapping_ != nullptr) {
        ::munmap(mapping_, size_);
    }
#endif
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
