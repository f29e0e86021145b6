#pragma once

#if !defined(_WIN32)
#include <unistd.h>
#endif

namespace shadelab::testing_support {

// Whether taking a file's read permission away makes it unreadable for this process: not for
// root, and not on Windows, where permissions only set the read-only attribute.
inline bool readPermissionIsEnforced() {
#if defined(_WIN32)
    return false;
#else
    return ::geteuid() != 0;
#endif
}

}  // namespace shadelab::testing_support
