#pragma once
// The step the atomic writers share: a new temporary file, written whole and flushed to disk.
#include <functional>
#include <optional>
#include <ostream>
#include <string>

namespace gp::detail {

// Creates `tmp` (never an existing file) with permission bits `mode` (else 0666 less the
// umask), streams `writer` into it and flushes it to disk. On failure removes it and throws
// InputError(where, ...) saying why (a full disk is named as such).
void write_new_file(const std::string& tmp, const std::string& where, std::optional<unsigned> mode,
                    const std::function<void(std::ostream&)>& writer);

// The permission bits of the regular file `target` replaces, if there is one.
std::optional<unsigned> existing_mode(const std::string& target);

}   // namespace gp::detail
