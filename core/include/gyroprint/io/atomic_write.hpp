#pragma once
// Atomic file output: the content goes to a temporary file in the target's folder, which is
// flushed and renamed over the target only when everything was written. On any failure the
// temporary file is removed, the target is untouched, and an InputError says why.
#include <functional>
#include <ostream>
#include <string>

namespace gp {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

// For writers that need a file name (HDF5): `writer` receives the temporary path to create.
void write_path_atomically(const std::string& path, const std::function<void(const std::string& tmp)>& writer);

} // namespace gp
