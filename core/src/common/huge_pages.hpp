#pragma once
// Transparent-huge-page hint for large buffers (private to the core).
#include <cstddef>

namespace gp {

// Asks the kernel for transparent huge pages on the 2 MiB-aligned interior of
// [data, data + bytes). A no-op for buffers under 4 MiB (no whole huge page worth it) and
// where madvise(MADV_HUGEPAGE) does not exist. Only a hint: it never fails and never
// changes the contents; it cuts the page-fault cost when a big buffer is first filled.
void advise_huge_pages(const void* data, std::size_t bytes) noexcept;

}   // namespace gp
