#pragma once

#include <string>
#include <vector>

namespace shadelab {

// Commands for the viewer on its standard input (`shadelab view --stdin-commands`), one per
// line, read between frames without ever waiting for input, so that a script, an editor or a
// terminal can drive a running viewer:
//   load PATH   load a scene, as dropping the file on the window does
//   stats       print "shadelab: stats frames=N vulkan-objects=N" (live Vulkan objects)
// POSIX only (poll on a pipe or terminal); on Windows the option is refused.
class ViewerCommands {
  public:
    explicit ViewerCommands(bool enabled);

    // The complete lines that have arrived since the last call (none once input has ended).
    std::vector<std::string> poll();

  private:
    bool open_ = false;
    std::string pending_;  // bytes of a line not yet complete
};

}  // namespace shadelab
