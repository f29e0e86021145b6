#pragma once

#include <string>
#include <string_view>

namespace shadelab {

// `text` with every control character but tab (and DEL) written as "\xNN". Messages quote file
// contents and arguments, which may hold line breaks (a lone CR, a form feed) or terminal escape
// sequences; printed through this, each message stays one line of plain text. Other bytes,
// UTF-8 included, pass unchanged.
std::string printableLine(std::string_view text);

}  // namespace shadelab
