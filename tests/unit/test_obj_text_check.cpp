// Strict validation of OBJ text: every rejection names the line and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "obj_test_support.hpp"
#include "scene/obj/obj_loader.hpp"
#include "scene/obj/obj_text_check.hpp"

namespace shadelab {
namespace {

using testing_support::countWarningsContaining;
using testing_support::kQuadVertices;
using testing_support::userErrorOf;

std::string rejectionOf(const std::string& obj) {
    return userErrorOf([&] { loadObjFromText(obj, "", "model.obj"); });
}

std::string withQuad(const std::string& extra) {
    return std::string(kQuadVertices) + extra + "f 1 2 3 4\n";
}

// --- numbers -------------------------------------------------------------------------------

TEST(ObjTextCheck, RejectsNonNumbersWithTheirLine) {
    EXPECT_EQ(rejectionOf(withQuad("v 1 2 nan\n")), "model.obj:5: 'nan' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("v inf 0 0\n")), "model.obj:5: 'inf' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("v -infinity 0 0\n")),
              "model.obj:5: '-infinity' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("v 1.#IND 0 0\n")), "model.obj:5: '1.#IND' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("v 1 two 3\n")), "model.obj:5: 'two' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("v 0x1p3 0 0\n")), "model.obj:5: '0x1p3' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("v 1,5 0 0\n")), "model.obj:5: '1,5' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("v 1e 0 0\n")), "model.obj:5: '1e' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("v +-1 0 0\n")), "model.obj:5: '+-1' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("vn 0 0 nan\n")), "model.obj:5: 'nan' is not a number");
    EXPECT_EQ(rejectionOf(withQuad("vt 0.5 x\n")), "model.obj:5: 'x' is not a number");
}

TEST(ObjTextCheck, RejectsNumbersThatDoNotFitInAFloat) {
    EXPECT_EQ(rejectionOf(withQuad("v 1e39 0 0\n")), "model.obj:5: 1e39 does not fit in a float");
    EXPECT_EQ(rejectionOf(withQuad("v 0 -1e400 0\n")),
              "model.obj:5: -1e400 does not fit in a float");
    EXPECT_EQ(rejectionOf(withQuad("vn 0 0 3.5e38\n")),
              "model.obj:5: 3.5e38 does not fit in a float");
}

TEST(ObjTextCheck, AcceptsOrdinaryNumberSpellings) {
    const Scene scene = loadObjFromText(
        "v +1 .5 -2.\nv 1e-400 1E2 -0\nv 3.4e38 0 0 1\nv 0 1 0 1 0.5 0.5\nv 0 0 1 1 0.1 0.2 0.3\n"
        "f 1 2 3\nf 3 4 5\n",
        "", "numbers");
    ASSERT_EQ(scene.triangleCount(), 2u);
    EXPECT_EQ(scene.vertices[0].position, glm::vec3(1.0f, 0.5f, -2.0f));
    // Too small for a double, so zero, not an error.
    EXPECT_EQ(scene.vertices[1].position, glm::vec3(0.0f, 100.0f, 0.0f));
    EXPECT_FLOAT_EQ(scene.bounds.max.x, 3.4e38f);
}

TEST(ObjTextCheck, RejectsWrongNumberCounts) {
    EXPECT_EQ(rejectionOf(withQuad("v 1 2\n")),
              "model.obj:5: v takes 3, 4, 6 or 7 numbers (x y z, an optional w, optional r g b), "
              "found 2");
    EXPECT_NE(rejectionOf(withQuad("v 1 2 3 4 5\n")).find("model.obj:5: v takes"),
              std::string::npos);
    EXPECT_EQ(rejectionOf(withQuad("vn 0 1\n")), "model.obj:5: vn takes 3 numbers, found 2");
    EXPECT_EQ(rejectionOf(withQuad("vt 0 0 0 0\n")),
              "model.obj:5: vt takes 1 to 3 numbers, found 4");
    EXPECT_EQ(rejectionOf(withQuad("vt\n")), "model.obj:5: vt takes 1 to 3 numbers, found 0");
}

TEST(ObjTextCheck, RejectsTrailingCommentsWithAHint) {
    EXPECT_EQ(rejectionOf(withQuad("v 1 2 3 # corner\n")),
              "model.obj:5: '#' is not a number (comments must be on a line of their own)");
}

// --- faces ---------------------------------------------------------------------------------

std::string hundredVertices() {
    std::string text;
    for (int i = 0; i < 100; ++i) {
        text += "v " + std::to_string(i) + " " + std::to_string(i % 7) + " 0\n";
    }
    return text;
}

TEST(ObjTextCheck, RejectsFaceIndicesPastWhatIsDefinedBeforeTheLine) {
    // Line 101 is the face; the 120th vertex does not exist (yet).
    EXPECT_EQ(rejectionOf(hundredVertices() + "f 1 2 120\n"),
              "model.obj:101: face refers to vertex 120, but only 100 vertices are defined "
              "before this line");
    // Defined later in the file does not count.
    EXPECT_EQ(rejectionOf("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n"),
              "model.obj:3: face refers to vertex 3, but only 2 vertices are defined before "
              "this line");
    EXPECT_EQ(rejectionOf("v 0 0 0\nf 1 1 2\n"),
              "model.obj:2: face refers to vertex 2, but only 1 vertex is defined before this "
              "line");
}

TEST(ObjTextCheck, RejectsIndexZeroAndHugeIndices) {
    EXPECT_EQ(rejectionOf(withQuad("f 1 0 2\n")),
              "model.obj:5: face vertex '0' uses index 0; OBJ indices start at 1");
    EXPECT_EQ(rejectionOf(withQuad("f 1 2 99999999999\n")),
              "model.obj:5: face refers to vertex 99999999999, but only 4 vertices are defined "
              "before this line");
    EXPECT_EQ(rejectionOf(withQuad("f 1 2 -99999999999999999999999\n")),
              "model.obj:5: face refers to vertex -99999999999999999999999, but only 4 vertices "
              "are defined before this line");
}

TEST(ObjTextCheck, NegativeIndicesMustNotReachBeforeTheFirstElement) {
    EXPECT_EQ(rejectionOf(withQuad("f -1 -2 -5\n")),
              "model.obj:5: face refers to vertex -5, but only 4 vertices are defined before "
              "this line");
    const Scene scene = loadObjFromText(withQuad("f -4 -3 -2\n"), "", "relative");
    EXPECT_EQ(scene.triangleCount(), 3u);
}

TEST(ObjTextCheck, ChecksNormalAndTexcoordIndicesToo) {
    EXPECT_EQ(rejectionOf(withQuad("vn 0 0 1\nf 1//1 2//1 3//2\n")),
              "model.obj:6: face refers to normal 2, but only 1 normal is defined before this "
              "line");
    EXPECT_EQ(rejectionOf(withQuad("f 1/1 2/1 3/1\n")),
              "model.obj:5: face refers to texture coordinate 1, but only 0 texture "
              "coordinates are defined before this line");
    const Scene scene = loadObjFromText(
        withQuad("vt 0 0\nvn 0 0 1\nf 1/1 2/1 3/1\nf 1/1/1 2//1 3/-1/-1\n"), "", "forms");
    EXPECT_EQ(scene.triangleCount(), 4u);
}

TEST(ObjTextCheck, RejectsMalformedFaceVertices) {
    const std::string expected =
        " is not a valid face vertex (expected v, v/t, v//n or v/t/n, with non-zero integer "
        "indices)";
    EXPECT_EQ(rejectionOf(withQuad("vt 0 0\nvn 0 0 1\nf 1/1/1/1 2 3\n")),
              "model.obj:7: '1/1/1/1'" + expected);
    EXPECT_EQ(rejectionOf(withQuad("f 1/ 2 3\n")), "model.obj:5: '1/'" + expected);
    EXPECT_EQ(rejectionOf(withQuad("f /1 2 3\n")), "model.obj:5: '/1'" + expected);
    EXPECT_EQ(rejectionOf(withQuad("f 1// 2 3\n")), "model.obj:5: '1//'" + expected);
    EXPECT_EQ(rejectionOf(withQuad("f 1 2 x\n")), "model.obj:5: 'x'" + expected);
    EXPECT_EQ(rejectionOf(withQuad("f 1 2 1.5\n")), "model.obj:5: '1.5'" + expected);
    EXPECT_EQ(rejectionOf(withQuad("f 1 2 +3\n")), "model.obj:5: '+3'" + expected);
    EXPECT_EQ(rejectionOf(withQuad("f 1 2 3 # tri\n")),
              "model.obj:5: '#'" + expected + "; comments must be on a line of their own");
}

TEST(ObjTextCheck, RequiresAMaterialNameAfterUsemtl) {
    EXPECT_EQ(rejectionOf(withQuad("usemtl\n")), "model.obj:5: usemtl needs a material name");
}

// --- warnings ------------------------------------------------------------------------------

TEST(ObjTextCheck, SkipsShortFacesWithOneCountedWarning) {
    const Scene scene = loadObjFromText(withQuad("f 1\nf 1 2\nf 2 3\n"), "", "model.obj");
    EXPECT_EQ(scene.triangleCount(), 2u);
    ASSERT_EQ(countWarningsContaining(scene, "fewer than 3 vertices"), 1);
    EXPECT_EQ(countWarningsContaining(scene, "model.obj:5: 3 face(s) with fewer than 3 vertices"),
              1)
        << testing_support::allWarnings(scene);
}

TEST(ObjTextCheck, IgnoresLinesAndPointsWithOneWarning) {
    const Scene scene = loadObjFromText(withQuad("l 1 2\np 3\nl 2 3 4\n"), "", "model.obj");
    EXPECT_EQ(scene.triangleCount(), 2u);
    EXPECT_EQ(countWarningsContaining(scene,
                                      "model.obj:5: 3 line (l) and point (p) element(s) "
                                      "ignored"),
              1)
        << testing_support::allWarnings(scene);
}

TEST(ObjTextCheck, NamesUnknownStatementsInOneWarning) {
    const Scene scene = loadObjFromText(
        withQuad("vp 0.5 0.5\ncstype bspline\ncurv 0 1 1 2\nvp 0.1\ng grp\no obj\ns 1\n"), "",
        "model.obj");
    EXPECT_EQ(scene.triangleCount(), 2u);
    EXPECT_EQ(countWarningsContaining(scene,
                                      "model.obj:5: ignored 4 line(s) with unsupported "
                                      "statements: vp, cstype, curv"),
              1)
        << testing_support::allWarnings(scene);
}

TEST(ObjTextCheck, RejectsModelsWithNothingToDraw) {
    EXPECT_EQ(rejectionOf(std::string(kQuadVertices)), "model.obj: no faces to render");
    EXPECT_EQ(rejectionOf(std::string(kQuadVertices) + "l 1 2\np 3\n"),
              "model.obj: no faces to render");
    EXPECT_EQ(rejectionOf(std::string(kQuadVertices) + "f 1 2\n"), "model.obj: no faces to render");
    EXPECT_EQ(rejectionOf("# just a comment\n\n   \n"), "model.obj: no faces to render");
    EXPECT_EQ(rejectionOf(""), "model.obj: is empty, no faces to render");
}

// --- encoding and line ends ----------------------------------------------------------------

TEST(ObjTextCheck, StripsAUtf8ByteOrderMark) {
    const Scene scene = loadObjFromText("\xEF\xBB\xBF" + withQuad(""), "", "bom");
    EXPECT_EQ(scene.triangleCount(), 2u);
    EXPECT_TRUE(scene.warnings.empty()) << testing_support::allWarnings(scene);
}

TEST(ObjTextCheck, RejectsUtf16AndBinaryData) {
    EXPECT_EQ(rejectionOf(std::string("\xFF\xFEv\0 \0", 6)),
              "model.obj: is UTF-16 text; save it as UTF-8");
    EXPECT_EQ(rejectionOf(std::string("\xFE\xFF\0v\0 ", 6)),
              "model.obj: is UTF-16 text; save it as UTF-8");
    EXPECT_EQ(rejectionOf(std::string("v\0 \0", 4)),
              "model.obj:1: contains a NUL byte; is it a binary file, or UTF-16 text?");
    EXPECT_EQ(rejectionOf(withQuad(std::string("# x\0y\n", 6))),
              "model.obj:5: contains a NUL byte; is it a binary file, or UTF-16 text?");
}

TEST(ObjTextCheck, AcceptsCrlfLoneCrAndAMissingFinalNewline) {
    const std::string crlf = "v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nf 1 2 3\r\nf 1 2 x\r\n";
    EXPECT_EQ(rejectionOf(crlf), std::string("model.obj:5: 'x' is not a valid face vertex "
                                             "(expected v, v/t, v//n or v/t/n, with non-zero "
                                             "integer indices)"))
        << "line numbers count CRLF once";
    const Scene windows = loadObjFromText("v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nf 1 2 3\r\n", "", "a");
    EXPECT_EQ(windows.triangleCount(), 1u);
    const Scene classicMac = loadObjFromText("v 0 0 0\rv 1 0 0\rv 1 1 0\rf 1 2 3", "", "b");
    EXPECT_EQ(classicMac.triangleCount(), 1u);
    const Scene noFinalNewline = loadObjFromText("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3", "", "c");
    EXPECT_EQ(noFinalNewline.triangleCount(), 1u);
    EXPECT_EQ(noFinalNewline.vertices.size(), 3u);
}

TEST(ObjTextCheck, HandlesVeryLongLines) {
    // A 2 MB comment and a face with 20000 corners (fanned, since it is over the ear-clip limit).
    std::string text = "# " + std::string(2'000'000, 'x') + "\n";
    std::string face = "f";
    for (int i = 0; i < 20000; ++i) {
        const double angle = 6.283185307179586 * i / 20000;
        char line[64];
        std::snprintf(line, sizeof line, "v %.9g %.9g 0\n", std::cos(angle), std::sin(angle));
        text += line;
        std::snprintf(line, sizeof line, " %d", i + 1);
        face += line;
    }
    text += face + "\n";
    const Scene scene = loadObjFromText(text, "", "long");
    EXPECT_EQ(scene.triangleCount(), 19998u);
    EXPECT_EQ(countWarningsContaining(scene,
                                      "long:20002: 1 polygon(s) with more than 4096 "
                                      "vertices split as a fan"),
              1)
        << testing_support::allWarnings(scene);
}

TEST(ObjTextCheck, ReportsCountsAndMtllibNamesDirectly) {
    const ObjTextCheck check = checkObjText(
        "mtllib a.mtl my\\ mats.mtl  b.mtl \nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
        "vt 0 0\nusemtl x\nf 1 2 3\nusemtl y\nf 3 2 1\n",
        "m.obj");
    EXPECT_EQ(check.positionCount, 3u);
    EXPECT_EQ(check.normalCount, 1u);
    EXPECT_EQ(check.texcoordCount, 1u);
    EXPECT_EQ(check.faceCount, 2u);
    EXPECT_EQ(check.usemtlLines, (std::vector<std::size_t>{7, 9}));
    ASSERT_EQ(check.mtllibs.size(), 3u);
    EXPECT_EQ(check.mtllibs[0].name, "a.mtl");
    EXPECT_EQ(check.mtllibs[1].name, "my mats.mtl");
    EXPECT_EQ(check.mtllibs[2].name, "b.mtl");
    EXPECT_EQ(check.mtllibs[2].line, 1u);
}

}  // namespace
}  // namespace shadelab
