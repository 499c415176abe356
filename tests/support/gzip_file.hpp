#pragma once
// Decompresses a gzip test fixture in-process. Tests avoid spawning `gzip`: forking from a
// multi-threaded process aborts under ThreadSanitizer.
#include <string>

namespace gyroprint::test {

// Writes the decompressed contents of `gz` to `out`; returns false (and leaves no file) when
// either cannot be read or written.
bool gunzip_file(const std::string& gz, const std::string& out);

}   // namespace gyroprint::test
