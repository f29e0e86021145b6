#include <gtest/gtest.h>

#include "cli/value_parsers.hpp"
#include "util/errors.hpp"

namespace shadelab {
namespace {

TEST(ValueParsers, ParsesVectorsSizesAndLights) {
    EXPECT_EQ(parseVec3("--x", "1,-2.5,+3e1"), glm::vec3(1, -2.5f, 30));
    const ImageSize size = parseSize("--size", "1920x1080");
    EXPECT_EQ(size.width, 1920u);
    EXPECT_EQ(size.height, 1080u);
    const PointLight light = parseLight("--light", "0,9.3,-3:1,1,0.8");
    EXPECT_EQ(light.position, glm::vec3(0, 9.3f, -3));
    EXPECT_EQ(light.color, glm::vec3(1, 1, 0.8f));
    EXPECT_DOUBLE_EQ(parseNumber("--fov", "45", 1, 170), 45.0);
}

TEST(ValueParsers, RejectsMalformedValuesNamingTheOption) {
    const char* badVectors[] = {"",        "1,2",     "1,2,3,4",   "a,b,c",    "1,,3",
                                "nan,0,0", "inf,0,0", "1e999,0,0", "0x10,0,0", "1 ,2,3"};
    for (const char* text : badVectors) {
        try {
            parseVec3("--ambient", text);
            ADD_FAILURE() << "accepted '" << text << "'";
        } catch (const UsageError& error) {
            EXPECT_NE(std::string(error.what()).find("--ambient"), std::string::npos);
        }
    }
    for (const char* text : {"0x5", "5x0", "100000x100000", "12", "x", "1280x", "-5x5", "5x5x5"}) {
        EXPECT_THROW(parseSize("--size", text), UsageError) << text;
    }
    for (const char* text : {"1,2", "1,2,3", "1,2,3:1,1", "1,2,3:-1,0,0", "1,2,3:1,1,1:1"}) {
        EXPECT_THROW(parseLight("--light", text), UsageError) << text;
    }
    EXPECT_THROW(parseNumber("--fov", "0", 1, 170), UsageError);
    EXPECT_THROW(parseNumber("--fov", "ninety", 1, 170), UsageError);
}

}  // namespace
}  // namespace shadelab
