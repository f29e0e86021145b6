#pragma once

#include <string>

#include <gtest/gtest.h>

#include "util/errors.hpp"

namespace shadelab::testing_support {

// The message of the UserError `action` throws, or "" (a test failure) if it throws none.
std::string userErrorOf(const auto& action) {
    try {
        action();
    } catch (const UserError& error) {
        return error.what();
    }
    ADD_FAILURE() << "expected a UserError";
    return {};
}

}  // namespace shadelab::testing_support
