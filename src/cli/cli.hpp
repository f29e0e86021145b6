#pragma once

namespace shadelab {

// Parses the command line and runs the chosen command; returns the process exit code.
// Throws UsageError (exit 2) for malformed command lines and UserError (exit 1) for bad
// input, which main() turns into one line on stderr.
int runCli(int argc, char** argv);

}  // namespace shadelab
