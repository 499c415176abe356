#pragma once
// Protection of a read-only file mapping against the file shrinking under it.
//
// Touching a mapped page beyond the new end of a truncated file raises SIGBUS, which would
// kill the process (the CLI, or the GUI with every open dataset). While a MappingGuard lives,
// a SIGBUS inside its range replaces the rest of the mapping with zero pages and marks the
// guard; the reader then sees NUL bytes, and its caller asks truncated() and reports the file
// as changed while read. A SIGBUS anywhere else goes to the handler that was there before.
#include <cstddef>

namespace gp::textio {

class MappingGuard {
public:
    MappingGuard(const void* base, std::size_t size) noexcept;
    ~MappingGuard();
    MappingGuard(const MappingGuard&) = delete;
    MappingGuard& operator=(const MappingGuard&) = delete;
    // The file shrank while mapped: what was read from the range is not the file's content.
    bool truncated() const noexcept;
    // False when every slot was taken: the range is not protected, the caller reads instead.
    bool active() const noexcept { return slot_ >= 0; }

private:
    int slot_ = -1;
};

}   // namespace gp::textio
