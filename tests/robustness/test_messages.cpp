// Messages quote file contents and arguments; printed, each must stay one line of plain text.
#include <gtest/gtest.h>

#include "cli/value_parsers.hpp"
#include "util/errors.hpp"
#include "util/printable.hpp"

namespace shadelab {
namespace {

TEST(Messages, ControlCharactersAreEscaped) {
    EXPECT_EQ(printableLine("model.obj:3: '1\x0b"
                            "2' is not a number"),
              "model.obj:3: '1\\x0b2' is not a number");
    EXPECT_EQ(printableLine("a\nb\rc\x1b[2J\x7f"), "a\\x0ab\\x0dc\\x1b[2J\\x7f");
    EXPECT_EQ(printableLine("--shading a\tb"), "--shading a\tb");  // a tab stays on the line
    EXPECT_EQ(printableLine("modèle ü 三角.obj"), "modèle ü 三角.obj");
    EXPECT_EQ(printableLine(""), "");
}

TEST(Messages, NegativeColoursAreUsageErrors) {
    EXPECT_THROW(parseColor("--ambient", "-1,0,0"), UsageError);
    EXPECT_THROW(parseColor("--background", "0,0,-0.001"), UsageError);
    EXPECT_THROW(parseColor("--ambient", "nan,0,0"), UsageError);
    try {
        parseColor("--ambient", "0,-1,0");
    } catch (const UsageError& error) {
        EXPECT_STREQ(error.what(), "--ambient 0,-1,0: colour components must not be negative");
    }
    const glm::vec3 colour = parseColor("--ambient", "0,0.5,+2");
    EXPECT_EQ(colour, glm::vec3(0.0f, 0.5f, 2.0f));
}

}  // namespace
}  // namespace shadelab
