#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/key_bindings.hpp"

namespace shadelab {
namespace {

// The help overlay and the README's controls table describe the same keys.
TEST(KeyBindings, TheReadmeListsEveryBinding) {
    std::ifstream file(std::string(SHADELAB_SOURCE_DIR) + "/README.md");
    ASSERT_TRUE(file) << "README.md not found";
    std::stringstream text;
    text << file.rdbuf();
    const std::string readme = text.str();
    for (const KeyBinding& binding : keyBindings()) {
        const std::string row =
            "| " + std::string(binding.keys) + " | " + std::string(binding.action) + " |";
        EXPECT_NE(readme.find(row), std::string::npos) << "README.md lacks the row: " << row;
    }
}

}  // namespace
}  // namespace shadelab
