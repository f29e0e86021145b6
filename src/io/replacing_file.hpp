#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "io/file_descriptor.hpp"

namespace shadelab {

// Writes a file so that, whatever goes wrong (disk full, a file size limit, an exception while
// the content is produced), the path ends up either with the complete new content or as it was
// before: the bytes go into a temporary file beside it, which commit() renames over the path and
// the destructor otherwise removes. A symbolic link at the path is replaced, not written through.
// Errors throw UserError "<path>: cannot be written: <reason>" or "<path>: write failed: ...".
class ReplacingFile {
  public:
    explicit ReplacingFile(const std::filesystem::path& path);
    ~ReplacingFile();
    ReplacingFile(const ReplacingFile&) = delete;
    ReplacingFile& operator=(const ReplacingFile&) = delete;

    void write(const void* data, std::size_t size);
    void write(std::string_view text) { write(text.data(), text.size()); }

    // Closes the temporary file and renames it over the path.
    void commit();

  private:
    std::filesystem::path path_;
    std::filesystem::path temporary_;
    FileDescriptor file_;
    bool committed_ = false;
};

}  // namespace shadelab
