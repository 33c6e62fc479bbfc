// File names recorded in JSON sidecars must be UTF-8: JSON holds UTF-8 text only, and a name
// such as `lm\xff\xfe.json` (Latin-1 on a Linux disk) made the whole fit or retime run, then
// fail writing its sidecar ("invalid UTF-8 byte") naming no file. The command line, the host
// and the nodes check names before any work, naming the bad bytes.
#pragma once

#include <string>
#include <string_view>

namespace mien {

// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past
// U+10FFFF).
bool is_utf8(std::string_view text);

// `text` with every byte of an ill-formed sequence shown as \xHH, the rest as it is.
std::string escape_non_utf8(std::string_view text);

}  // namespace mien
