#pragma once

#include <stdexcept>
#include <string>

namespace shadelab {

// A problem with what the user gave us (a file, a device choice, an option value). main()
// prints its message as one line and exits with 1.
class UserError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// A malformed command line. main() prints it as one line and exits with 2.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace shadelab
