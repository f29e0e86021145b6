#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace shadelab {

// Reads a whole file (or pipe). Throws UserError "<label>: no such file", "<label>: is a
// directory", "<label>: is a device, not a file" or "<label>: cannot be read: <reason>". An empty
// file is returned as an empty string; what that means is up to the caller.
std::string readTextFile(const std::filesystem::path& path, const std::string& label);

// Returns `raw` without a UTF-8 byte order mark. Throws UserError for text that is not UTF-8 or
// ASCII: a UTF-16 byte order mark, or any NUL byte (binary data, or UTF-16 without a mark).
std::string_view checkTextEncoding(std::string_view raw, const std::string& label);

}  // namespace shadelab
