#include "gzip_file.hpp"

#include <zlib.h>

#include <cstdio>
#include <vector>

namespace gyroprint::test {

bool gunzip_file(const std::string& gz, const std::string& out) {
    gzFile in = gzopen(gz.c_str(), "rb");
    if (!in) return false;
    std::FILE* f = std::fopen(out.c_str(), "wb");
    if (!f) {
        gzclose(in);
        return false;
    }
    std::vector<char> buf(1 << 16);
    bool ok = true;
    for (;;) {
        const int n = gzread(in, buf.data(), static_cast<unsigned>(buf.size()));
        if (n < 0) {
            ok = false;
            break;
        }
        if (n == 0) break;
        if (std::fwrite(buf.data(), 1, static_cast<std::size_t>(n), f) !=
            static_cast<std::size_t>(n)) {
            ok = false;
            break;
        }
    }
    ok = (gzclose(in) == Z_OK) && ok;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) std::remove(out.c_str());
    return ok;
}

}   // namespace gyroprint::test
