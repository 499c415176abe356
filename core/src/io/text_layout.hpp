#pragma once
// Private part of the text reader: where the data of a text file starts and how it is laid
// out (BOM, line ends, delimiter, decimal comma, header, the comment lines before the data).
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "text_format.hpp"

namespace gp::textio {

struct LineReader {
    const char* p;
    const char* end;
    std::size_t line = 0;   // number of the line last returned (1-based)
    char eol = '\n';        // '\r' for a file whose lines end in CR alone (classic Mac OS)

    bool next(std::string_view& out) {
        if (p >= end) return false;
        const char* nl =
            static_cast<const char*>(std::memchr(p, eol, static_cast<std::size_t>(end - p)));
        const char* e = nl ? nl : end;
        out = std::string_view(p, static_cast<std::size_t>(e - p));
        if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
        p = nl ? nl + 1 : end;
        ++line;
        return true;
    }
};

// "path:line", the `where` of an InputError about one line.
std::string at(const std::string& path, std::size_t line);

// Where the data starts and how it is laid out.
struct Layout {
    const char* begin = nullptr;   // after the BOM
    const char* end = nullptr;
    char delim = ',';
    char decimal_point = '.';
    char eol = '\n';
    std::vector<std::string> header;   // empty = no header
    std::size_t header_line = 0;
    const char* first_data = nullptr;   // start of the first data line
    std::size_t first_data_line = 0;
    std::size_t ncols = 0;
    std::vector<std::string> first_cells;
    std::vector<std::string> preamble;        // comment lines before the data, without '#' / '//'
    std::vector<std::size_t> preamble_line;   // their line numbers
};

// The layout of `f`; InputError(path, ...) for a file that is not text, empty, has only
// comments, a header without data or a line of more cells than a table has.
Layout analyze(const MappedFile& f, const std::string& path);

}   // namespace gp::textio
