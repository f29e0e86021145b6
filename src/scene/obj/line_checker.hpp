#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/obj/text_lines.hpp"
#include "util/errors.hpp"

namespace shadelab {

// What the OBJ and MTL checkers share: the file's label, the line being checked, and messages
// that name both as "label:line: what", the form editors and compilers use.
class LineChecker {
  protected:
    explicit LineChecker(const std::string& label) : label_(label) {}

    // Calls check(line) for every line of `body`, with line_ set to its 1-based number.
    template <typename Check>
    void forEachLine(std::string_view body, Check check) {
        LineReader lines(body);
        std::string_view line;
        while (lines.next(line)) {
            line_ = lines.lineNumber();
            check(line);
        }
    }

    // Calls check(keyword, tokens) for every line that holds a statement, with line_ set:
    // blank lines and comments (a first token starting with '#') hold none in either format.
    template <typename Check>
    void forEachStatement(std::string_view body, Check check) {
        forEachLine(body, [&](std::string_view line) {
            TokenReader tokens(line);
            std::string_view keyword;
            if (tokens.next(keyword) && keyword.front() != '#') {
                check(keyword, tokens);
            }
        });
    }

    [[noreturn]] void fail(const std::string& what) const { throw UserError(at(line_, what)); }
    // Records "label:line: what"; takeWarnings() hands them over once the check is done.
    void warn(std::size_t line, const std::string& what) { warnings_.push_back(at(line, what)); }
    std::vector<std::string> takeWarnings() { return std::move(warnings_); }

    std::string at(std::size_t line, const std::string& what) const {
        return label_ + ":" + std::to_string(line) + ": " + what;
    }

    const std::string& label_;  // outlives the checker: it is the caller's
    std::size_t line_ = 0;

  private:
    std::vector<std::string> warnings_;
};

}  // namespace shadelab
