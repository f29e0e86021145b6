#pragma once

namespace shadelab {

// The git commit the binary was built from ("unknown" outside a checkout); "-dirty" marks
// uncommitted changes to tracked files.
const char* gitCommit();

}  // namespace shadelab
