#pragma once

#include <optional>
#include <string>

namespace shadelab {

class Session;
class Renderer;

// Loads the OBJ at `path` and makes it the scene of `session` and `renderer`. On failure
// returns the one-line error and leaves both as they were. Dropping a file on the window and
// the panel's Load button both come here.
std::optional<std::string> switchScene(Session& session, Renderer& renderer,
                                       const std::string& path, bool useCache);

}  // namespace shadelab
