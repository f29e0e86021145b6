// shadelab: the command-line entry point. Every failure ends here as one line on stderr:
// exit code 2 for a malformed command line, 1 for bad input or a device failure.
#include <cstdio>
#include <exception>

#include "cli/cli.hpp"
#include "util/errors.hpp"
#include "util/printable.hpp"

int main(int argc, char** argv) {
    try {
        return shadelab::runCli(argc, argv);
    } catch (const shadelab::UsageError& error) {
        std::fprintf(stderr, "shadelab: %s\n", shadelab::printableLine(error.what()).c_str());
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "shadelab: error: %s\n",
                     shadelab::printableLine(error.what()).c_str());
        return 1;
    }
}
