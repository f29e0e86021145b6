#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct ObjTextCheckOptions {
    // Faces with more vertices than this are counted and reported in one warning (the
    // triangulator handles them differently).
    std::size_t longPolygonVertices = std::numeric_limits<std::size_t>::max();
};

struct MtllibReference {
    std::string name;  // as tinyobjloader passes it to the material reader, blanks trimmed
    std::size_t line = 0;
};

// What a successful check learned about an OBJ text.
struct ObjTextCheck {
    std::string_view body;  // the text to parse: the input without a UTF-8 byte order mark
    std::size_t positionCount = 0;
    std::size_t normalCount = 0;
    std::size_t texcoordCount = 0;
    std::size_t faceCount = 0;             // faces with at least 3 vertices
    std::vector<std::size_t> usemtlLines;  // the line of every usemtl, in file order
    std::vector<MtllibReference> mtllibs;  // every name on every mtllib line, in file order
    std::vector<std::string> warnings;     // "<label>:<line>: ..." lines
};

// Validates OBJ text strictly, before tinyobjloader (which reads malformed numbers and indices as
// 0 or garbage without complaint) sees it. Throws UserError "<label>:<line>: <problem>" for the
// first problem, and "<label>: no faces to render" when nothing drawable is left. Runs in linear
// time and allocates only for rare lines (usemtl, mtllib, unknown statements).
ObjTextCheck checkObjText(std::string_view text, const std::string& label,
                          const ObjTextCheckOptions& options = {});

// Splits what follows "mtllib " the way tinyobjloader does: on spaces, with '\' escaping the next
// character (so "my\ materials.mtl" is one name). Names are returned with blanks trimmed; empty
// names are dropped.
std::vector<std::string> splitMtllibNames(std::string_view rest);

}  // namespace shadelab
