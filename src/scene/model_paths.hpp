#pragma once

#include <filesystem>
#include <string>

namespace shadelab {

// True when `path` is `folder` or below it; both absolute and lexically normal. Files a model
// names (MTL libraries, textures, glTF buffers and images) must pass this: "../../etc/passwd"
// or an absolute path elsewhere is refused.
bool isInsideFolder(const std::filesystem::path& path, const std::filesystem::path& folder);

// `path` relative to `folder` when inside it, else as it is, for messages.
std::string relativeName(const std::filesystem::path& path, const std::filesystem::path& folder);

// A URI reference with its %XX escapes decoded (glTF URIs are percent-encoded); malformed
// escapes are kept as they are.
std::string percentDecoded(const std::string& uri);

}  // namespace shadelab
