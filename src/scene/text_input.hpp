#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace shadelab {

// Reads a whole regular file. Throws UserError "<label>: no such file", "<label>: is a
// directory", "<label>: is a named pipe (FIFO), not a regular file" (or a socket, a character or
// block device) or "<label>: cannot be read: <reason>", before reading anything (openInputFile).
// An empty file is returned as an empty string; what that means is up to the caller.
std::string readTextFile(const std::filesystem::path& path, const std::string& label);

struct FileDigest {
    std::uint64_t hash = 0;  // hash64 of the contents
    std::uint64_t size = 0;
};

// Hashes a file while reading it in small pieces, so a large model costs no memory to hash.
// Same errors as readTextFile.
FileDigest hashFile(const std::filesystem::path& path, const std::string& label);

// A file's contents without copying them: memory-mapped when it is not empty, read into memory
// otherwise (and on Windows). Same errors as readTextFile. Large models
// load faster this way: no buffer to zero and no copy out of the page cache.
class MappedText {
  public:
    MappedText(const std::filesystem::path& path, const std::string& label);
    ~MappedText();
    MappedText(const MappedText&) = delete;
    MappedText& operator=(const MappedText&) = delete;

    std::string_view text() const {
        return mapping_ != nullptr ? std::string_view(static_cast<const char*>(mapping_), size_)
                                   : std::string_view(fallback_);
    }

  private:
    void* mapping_ = nullptr;
    std::size_t size_ = 0;
    std::string fallback_;
};

// Returns `raw` without a UTF-8 byte order mark. Throws UserError for text that is not UTF-8 or
// ASCII: a UTF-16 byte order mark, or any NUL byte (binary data, or UTF-16 without a mark).
std::string_view checkTextEncoding(std::string_view raw, const std::string& label);

}  // namespace shadelab
