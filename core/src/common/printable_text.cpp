#include "common/printable_text.hpp"

#include <cstdio>

namespace gp {

std::string printable_text(std::string_view s, std::size_t max_bytes) {
    std::string r;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (i >= max_bytes && (c & 0xC0) != 0x80) return r + "...";
        if (c < 0x20 || c == 0x7f) {
            char b[8];
            std::snprintf(b, sizeof b, "\\x%02x", c);
            r += b;
        } else {
            r += static_cast<char>(c);
        }
    }
    return r;
}

}   // namespace gp
