#pragma once
// File output that never leaves a half-written file at the target's name.
//
// A regular file (or a name not yet taken) is written atomically: the content goes to a
// temporary file in the target's folder (temp_files.hpp), which is flushed to disk and renamed
// over the target only when everything was written; its permission bits are kept. On any
// failure the temporary file is removed, the target is untouched, and an InputError says why.
// A symbolic link is followed first, so that its target is replaced and the link stays a link.
//
// Anything else is written through, never replaced: "-", /dev/stdout, /dev/stderr,
// /dev/fd/N and /proc/self/fd/N write to that descriptor of this process; a character device
// (/dev/null, a serial port) or a FIFO is opened and written as it is. A folder is an error.
#include <functional>
#include <ostream>
#include <string>

namespace gp {

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& writer);

// For writers that need a file name (HDF5): `writer` receives the temporary path to create.
// A target that is written through gets the finished file copied into it.
void write_path_atomically(const std::string& path,
                           const std::function<void(const std::string& tmp)>& writer);

// The final target of `path` after following symbolic links of its last component (at most
// 40, like the kernel); `path` itself when it is not a link. A dangling link gives the name
// it points to, so that writing creates the link's target.
std::string resolve_output_links(const std::string& path);

}   // namespace gp
