#include "scene/text_input.hpp"

#include <algorithm>
#include <cerrno>
#include <system_error>
#include <vector>

#include "io/input_file.hpp"
#include "util/errors.hpp"
#include "util/hash.hpp"

#if !defined(_WIN32)
#include <sys/mman.h>
#endif

namespace shadelab {

std::string readTextFile(const std::filesystem::path& path, const std::string& label) {
    return readInputFile(path, label);
}

FileDigest hashFile(const std::filesystem::path& path, const std::string& label) {
    const InputFile file = openInputFile(path, label);
    std::vector<char> buffer(1 << 20);
    Hasher hasher;
    FileDigest digest;
    for (;;) {
        const long long got = file.descriptor.read(buffer.data(), buffer.size());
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
    const InputFile file = openInputFile(path, label);
    if (file.size > 0) {
        size_ = static_cast<std::size_t>(file.size);
        // MAP_POPULATE maps every page now: one pass instead of a fault per 4 KiB page.
        void* mapping =
            ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.descriptor.get(), 0);
        if (mapping != MAP_FAILED) {
            mapping_ = mapping;
            return;
        }
    }
    size_ = 0;
#endif
    // Empty files are read (mmap refuses a length of 0), and so is every file on Windows, which
    // has no mmap (CreateFileMapping would save a copy, in a code path no test here could run).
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
