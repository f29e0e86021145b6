#include "scene/obj/obj_text_check.hpp"

#include <algorithm>
#include <climits>

#include "scene/obj/line_checker.hpp"
#include "scene/obj/text_lines.hpp"
#include "scene/obj/text_numbers.hpp"
#include "scene/text_input.hpp"
#include "util/errors.hpp"

namespace shadelab {
namespace {

// Remembers how often something was seen and where first, for a single summary warning.
struct Occurrences {
    std::size_t count = 0;
    std::size_t firstLine = 0;

    void add(std::size_t line) {
        if (count++ == 0) {
            firstLine = line;
        }
    }
};

struct ElementKind {
    const char* singular;
    const char* plural;
};
constexpr ElementKind kVertex{"vertex", "vertices"};
constexpr ElementKind kTexcoord{"texture coordinate", "texture coordinates"};
constexpr ElementKind kNormal{"normal", "normals"};

std::string countOf(std::size_t n, const ElementKind& kind) {
    return std::to_string(n) + " " + (n == 1 ? kind.singular : kind.plural);
}

class ObjChecker : LineChecker {
  public:
    ObjChecker(const std::string& label, const ObjTextCheckOptions& options)
        : LineChecker(label), options_(options) {}

    ObjTextCheck run(std::string_view text) {
        result_.body = checkTextEncoding(text, label_);
        if (result_.body.empty()) {
            throw UserError(label_ + ": is empty, no faces to render");
        }
        forEachStatement(result_.body, [this](std::string_view keyword, TokenReader& tokens) {
            checkStatement(keyword, tokens);
        });
        addSummaryWarnings();
        result_.warnings = takeWarnings();
        if (result_.faceCount == 0) {
            throw UserError(label_ + ": no faces to render");
        }
        return std::move(result_);
    }

  private:
    void checkStatement(std::string_view keyword, TokenReader& tokens) {
        if (keyword == "v") {
            checkVertex(tokens);
        } else if (keyword == "f") {
            checkFace(tokens);
        } else if (keyword == "vn") {
            checkNormal(tokens);
        } else if (keyword == "vt") {
            const std::size_t n = checkNumbers(tokens, nullptr, 0);
            if (n < 1 || n > 3) {
                fail("vt takes 1 to 3 numbers, found " + std::to_string(n));
            }
            countElement(result_.texcoordCount, kTexcoord);
        } else if (keyword == "usemtl") {
            if (tokens.remainder().empty()) {
                fail("usemtl needs a material name");
            }
            result_.usemtlLines.push_back(line_);
        } else if (keyword == "mtllib") {
            checkMtllib(tokens.remainder());
        } else if (keyword == "l" || keyword == "p") {
            linesAndPoints_.add(line_);
        } else if (keyword == "g" || keyword == "o" || keyword == "s") {
            // Groups, objects and smoothing groups carry nothing we draw differently.
        } else {
            noteUnknown(keyword);
        }
    }

    // Checks every remaining token as a number, storing up to `capacity` values; returns the
    // token count.
    std::size_t checkNumbers(TokenReader& tokens, double* values, std::size_t capacity) {
        std::size_t n = 0;
        std::string_view token;
        while (tokens.next(token)) {
            double value = 0.0;
            const NumberStatus status = checkFloatToken(token, &value);
            if (status != NumberStatus::ok) {
                fail(describeBadNumber(token, status));
            }
            if (n < capacity) {
                values[n] = value;
            }
            ++n;
        }
        return n;
    }

    void countElement(std::size_t& count, const ElementKind& kind) {
        // tinyobjloader keeps counts and indices in int.
        if (count == static_cast<std::size_t>(INT_MAX)) {
            fail(std::string("too many ") + kind.plural);
        }
        ++count;
    }

    void checkVertex(TokenReader& tokens) {
        const std::size_t n = checkNumbers(tokens, nullptr, 0);
        if (n != 3 && n != 4 && n != 6 && n != 7) {
            fail("v takes 3, 4, 6 or 7 numbers (x y z, an optional w, optional r g b), found " +
                 std::to_string(n));
        }
        countElement(result_.positionCount, kVertex);
    }

    void checkNormal(TokenReader& tokens) {
        double xyz[3] = {};
        const std::size_t n = checkNumbers(tokens, xyz, 3);
        if (n != 3) {
            fail("vn takes 3 numbers, found " + std::to_string(n));
        }
        if (xyz[0] == 0.0 && xyz[1] == 0.0 && xyz[2] == 0.0) {
            zeroNormals_.add(line_);
        }
        countElement(result_.normalCount, kNormal);
    }

    void checkFace(TokenReader& tokens) {
        std::size_t vertexCount = 0;
        std::string_view ref;
        while (tokens.next(ref)) {
            checkFaceVertex(ref);
            ++vertexCount;
        }
        if (vertexCount < 3) {
            shortFaces_.add(line_);
            return;
        }
        if (vertexCount > options_.longPolygonVertices) {
            longPolygons_.add(line_);
        }
        ++result_.faceCount;
    }

    // One face vertex: v, v/t, v//n or v/t/n.
    void checkFaceVertex(std::string_view ref) {
        const std::size_t firstSlash = ref.find('/');
        const std::size_t secondSlash =
            firstSlash == std::string_view::npos ? firstSlash : ref.find('/', firstSlash + 1);
        if (secondSlash != std::string_view::npos &&
            ref.find('/', secondSlash + 1) != std::string_view::npos) {
            failMalformed(ref);
        }
        const std::string_view v = ref.substr(0, firstSlash);
        checkIndex(ref, v, result_.positionCount, kVertex);
        if (firstSlash == std::string_view::npos) {
            return;
        }
        if (secondSlash == std::string_view::npos) {
            checkIndex(ref, ref.substr(firstSlash + 1), result_.texcoordCount, kTexcoord);
            return;
        }
        const std::string_view t = ref.substr(firstSlash + 1, secondSlash - firstSlash - 1);
        if (!t.empty()) {
            checkIndex(ref, t, result_.texcoordCount, kTexcoord);
        }
        checkIndex(ref, ref.substr(secondSlash + 1), result_.normalCount, kNormal);
    }

    [[noreturn]] void failMalformed(std::string_view ref) const {
        std::string what = quoteToken(ref) +
                           " is not a valid face vertex (expected v, v/t, v//n or v/t/n, with "
                           "non-zero integer indices)";
        if (ref.front() == '#') {
            what += "; comments must be on a line of their own";
        }
        fail(what);
    }

    void checkIndex(std::string_view ref, std::string_view index, std::size_t defined,
                    const ElementKind& kind) const {
        const IndexToken parsed = parseIndexToken(index);
        if (!parsed.valid) {
            failMalformed(ref);
        }
        if (parsed.magnitude == 0) {
            fail("face vertex " + quoteToken(ref) + " uses index 0; OBJ indices start at 1");
        }
        // Negative indices count back from the last element defined so far (-1 = last).
        if (parsed.magnitude > defined) {
            fail("face refers to " + std::string(kind.singular) + " " + std::string(index) +
                 ", but only " + countOf(defined, kind) + " " + (defined == 1 ? "is" : "are") +
                 " defined before this line");
        }
    }

    void checkMtllib(std::string_view rest) {
        std::vector<std::string> names = splitMtllibNames(rest);
        if (names.empty()) {
            warn(line_, "mtllib names no file");
        }
        for (auto& name : names) {
            result_.mtllibs.push_back({std::move(name), line_});
        }
    }

    void noteUnknown(std::string_view keyword) {
        unknown_.add(line_);
        if (std::find(unknownNames_.begin(), unknownNames_.end(), keyword) != unknownNames_.end()) {
            return;
        }
        constexpr std::size_t kMaxNamed = 8;
        if (unknownNames_.size() < kMaxNamed) {
            unknownNames_.emplace_back(keyword.substr(0, 40));
        } else {
            moreUnknownNames_ = true;
        }
    }

    void addSummaryWarnings() {
        if (shortFaces_.count > 0) {
            warn(shortFaces_.firstLine,
                 std::to_string(shortFaces_.count) + " face(s) with fewer than 3 vertices skipped");
        }
        if (linesAndPoints_.count > 0) {
            warn(linesAndPoints_.firstLine, std::to_string(linesAndPoints_.count) +
                                                " line (l) and point (p) element(s) ignored");
        }
        if (unknown_.count > 0) {
            std::string names;
            for (const auto& name : unknownNames_) {
                names += (names.empty() ? "" : ", ") + name;
            }
            if (moreUnknownNames_) {
                names += ", ...";
            }
            warn(unknown_.firstLine, "ignored " + std::to_string(unknown_.count) +
                                         " line(s) with unsupported statements: " + names);
        }
        if (zeroNormals_.count > 0) {
            warn(zeroNormals_.firstLine,
                 std::to_string(zeroNormals_.count) +
                     " zero-length normal(s); faces using them get generated normals");
        }
        if (longPolygons_.count > 0) {
            warn(longPolygons_.firstLine,
                 std::to_string(longPolygons_.count) + " polygon(s) with more than " +
                     std::to_string(options_.longPolygonVertices) +
                     " vertices split as a fan, which may be wrong if they are concave");
        }
    }

    const ObjTextCheckOptions& options_;
    ObjTextCheck result_;
    Occurrences shortFaces_;
    Occurrences linesAndPoints_;
    Occurrences unknown_;
    Occurrences zeroNormals_;
    Occurrences longPolygons_;
    std::vector<std::string> unknownNames_;
    bool moreUnknownNames_ = false;
};

}  // namespace

ObjTextCheck checkObjText(std::string_view text, const std::string& label,
                          const ObjTextCheckOptions& options) {
    return ObjChecker(label, options).run(text);
}

std::vector<std::string> splitMtllibNames(std::string_view rest) {
    std::vector<std::string> names;
    std::string current;
    const auto flush = [&] {
        const std::size_t begin = current.find_first_not_of(" \t");
        if (begin != std::string::npos) {
            const std::size_t end = current.find_last_not_of(" \t");
            names.push_back(current.substr(begin, end - begin + 1));
        }
        current.clear();
    };
    bool escaping = false;
    for (const char c : rest) {
        if (escaping) {
            escaping = false;
            current += c;
        } else if (c == '\\') {
            escaping = true;
        } else if (c == ' ') {
            flush();
        } else {
            current += c;
        }
    }
    flush();
    return names;
}

}  // namespace shadelab
