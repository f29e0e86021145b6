#include "scene/model_paths.hpp"

#include <iterator>

namespace shadelab {

bool isInsideFolder(const std::filesystem::path& path, const std::filesystem::path& folder) {
    auto p = path.begin();
    for (auto f = folder.begin(); f != folder.end(); ++f, ++p) {
        // A trailing separator shows up as an empty last element of `folder`.
        if (f->empty() && std::next(f) == folder.end()) {
            break;
        }
        if (p == path.end() || *p != *f) {
            return false;
        }
    }
    return true;
}

std::string relativeName(const std::filesystem::path& path, const std::filesystem::path& folder) {
    if (isInsideFolder(path, folder)) {
        return path.lexically_relative(folder).string();
    }
    return path.string();
}

std::string percentDecoded(const std::string& uri) {
    const auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') {
            return c - '0';
        }
        if (c >= 'a' && c <= 'f') {
            return c - 'a' + 10;
        }
        if (c >= 'A' && c <= 'F') {
            return c - 'A' + 10;
        }
        return -1;
    };
    std::string out;
    out.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
            out.push_back(char(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
            i += 2;
        } else {
            out.push_back(uri[i]);
        }
    }
    return out;
}

}  // namespace shadelab
