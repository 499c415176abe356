#pragma once
// Text that comes from a file (a column name, a link target, a topic) shown in a message: a NUL
// would cut the message, control characters would garble the terminal, and a 10 MB name would
// drown it. Private to the core.
#include <cstddef>
#include <string>
#include <string_view>

namespace gp {

// `s` with control characters and DEL as \xNN, cut after `max_bytes` bytes (on a UTF-8
// character boundary) with "..." appended.
std::string printable_text(std::string_view s, std::size_t max_bytes = 80);

}   // namespace gp
