#pragma once

#include <cstddef>
#include <string_view>

namespace shadelab {

// Walks text line by line without copying. Line ends are "\n", "\r\n" and a lone "\r", exactly
// as tinyobjloader splits them, so the line numbers and element counts we report agree with what
// the parser later sees.
class LineReader {
  public:
    explicit LineReader(std::string_view text) : text_(text) {}

    // Returns false once the text is used up; otherwise `line` is the next line, without its end.
    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) {
            return false;
        }
        const char* data = text_.data();
        const std::size_t size = text_.size();
        std::size_t end = pos_;
        while (end < size && data[end] != '\n' && data[end] != '\r') {
            ++end;
        }
        line = text_.substr(pos_, end - pos_);
        if (end < size && data[end] == '\r' && end + 1 < size && data[end + 1] == '\n') {
            ++end;
        }
        pos_ = end + 1;
        ++lineNumber_;
        return true;
    }

    // 1-based number of the line last returned by next().
    std::size_t lineNumber() const { return lineNumber_; }

  private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t lineNumber_ = 0;
};

inline bool isBlank(char c) {
    return c == ' ' || c == '\t';
}

// Splits one line into tokens separated by spaces and tabs (the only separators tinyobjloader
// knows; any other byte is part of a token and so gets rejected where a number belongs).
class TokenReader {
  public:
    explicit TokenReader(std::string_view line) : rest_(line) {}

    bool next(std::string_view& token) {
        std::size_t begin = 0;
        while (begin < rest_.size() && isBlank(rest_[begin])) {
            ++begin;
        }
        if (begin == rest_.size()) {
            rest_ = {};
            return false;
        }
        std::size_t end = begin;
        while (end < rest_.size() && !isBlank(rest_[end])) {
            ++end;
        }
        token = rest_.substr(begin, end - begin);
        rest_.remove_prefix(end);
        return true;
    }

    // What is left of the line, without surrounding blanks (names may contain spaces).
    std::string_view remainder() const {
        std::size_t begin = 0;
        std::size_t end = rest_.size();
        while (begin < end && isBlank(rest_[begin])) {
            ++begin;
        }
        while (end > begin && isBlank(rest_[end - 1])) {
            --end;
        }
        return rest_.substr(begin, end - begin);
    }

  private:
    std::string_view rest_;
};

}  // namespace shadelab
