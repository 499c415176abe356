// The layout of a text recording (text_layout.hpp).
#include "text_layout.hpp"

#include <algorithm>

#include "gyroprint/common/error.hpp"
#include "comment_rate.hpp"

namespace gp::textio {
namespace {

// Header cells; with whitespace delimiters a "[unit]" or "(unit)" token belongs to the name before it.
std::vector<std::string> split_header(std::string_view line, char delim) {
    std::string_view l = trim(line);
    while (!l.empty() && l.front() == '#') l = trim(l.substr(1));
    std::vector<std::string_view> cells;
    split_cells(l, delim, cells);
    std::vector<std::string> out;
    for (auto c : cells) {
        if (delim == kWhitespace && !out.empty() && !c.empty() &&
            (c.front() == '[' || c.front() == '(')) {
            out.back() += " ";
            out.back() += c;
        } else {
            out.emplace_back(c);
        }
    }
    return out;
}

bool all_names(const std::vector<std::string>& cells) {
    if (cells.empty()) return false;
    // A delimiter at the end of every line (Excel, many loggers) leaves one empty name last; its
    // column of empty cells is never a channel.
    const std::size_t n =
        cells.size() >= 2 && cells.back().empty() ? cells.size() - 1 : cells.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::string& c = cells[i];
        double v;
        if (c.empty() || parse_number(c, v) != NumberStatus::NotNumber) return false;
        auto s = lower(c);
        if (s == "nan" || s == "inf" || s == "-inf" || s == "+inf" || s == "-nan") return false;
    }
    return true;
}

// A line of millions of cells (a 2 GiB file without line ends, a binary file that passed the
// NUL check) would become millions of channels, each with its own buffer: gigabytes before any
// message. Counted before anything is split. 100000 is ten times the widest export seen.
constexpr std::size_t kMaxColumns = 100000;

void check_width(std::string_view line, char delim, const std::string& where) {
    std::size_t cells = 1;
    if (delim == kWhitespace) {
        for (std::size_t i = 1; i < line.size(); ++i)
            if (is_blank(line[i - 1]) && !is_blank(line[i])) ++cells;
    } else {
        cells += static_cast<std::size_t>(std::count(line.begin(), line.end(), delim));
    }
    if (cells > kMaxColumns)
        throw InputError(where,
                         "the line has " + std::to_string(cells) + " cells (" +
                             std::to_string(line.size()) + " bytes); at most " +
                             std::to_string(kMaxColumns) +
                             " columns are read (a file without line ends, or not a table?)");
}

std::string comment_text(std::string_view line) {
    std::string_view t = trim(line);
    if (!t.empty() && t.front() == '#')
        t.remove_prefix(1);
    else if (t.size() >= 2 && t[0] == '/' && t[1] == '/')
        t.remove_prefix(2);
    return std::string(trim(t));
}

}   // namespace

std::string at(const std::string& path, std::size_t line) {
    return path + ":" + std::to_string(line);
}

Layout analyze(const MappedFile& f, const std::string& path) {
    Layout L;
    const char* d = f.data();
    std::size_t n = f.size();
    if (n >= 2 &&
        ((static_cast<unsigned char>(d[0]) == 0xFF && static_cast<unsigned char>(d[1]) == 0xFE) ||
         (static_cast<unsigned char>(d[0]) == 0xFE && static_cast<unsigned char>(d[1]) == 0xFF)))
        throw InputError(path, "not a text file (binary or UTF-16); expected UTF-8 or ASCII text");
    if (n > 0 && std::memchr(d, 0, n) != nullptr)
        throw InputError(path, "not a text file (binary or UTF-16): it contains NUL bytes");
    if (n >= 3 && static_cast<unsigned char>(d[0]) == 0xEF &&
        static_cast<unsigned char>(d[1]) == 0xBB && static_cast<unsigned char>(d[2]) == 0xBF) {
        d += 3;
        n -= 3;
    }
    L.begin = d;
    L.end = d + n;
    if (blank_line(std::string_view(d, n)) ||
        std::all_of(d, d + n, [](char c) { return is_blank(c) || c == '\r' || c == '\n'; }))
        throw InputError(path, "empty file: expected rows of numbers");

    // No LF anywhere but a CR: lines end in CR alone. Read as such, not as one long line.
    if (!std::memchr(d, '\n', n) && std::memchr(d, '\r', n)) L.eol = '\r';
    LineReader r{d, d + n, 0, L.eol};
    std::string_view line;
    std::string_view hash_line;
    std::size_t hash_no = 0;
    bool any_comment = false;
    while (true) {
        const char* line_start = r.p;
        if (!r.next(line)) break;
        if (blank_line(line)) continue;
        if (comment_line(line)) {
            any_comment = true;
            if (L.preamble.size() < 200) {
                L.preamble.push_back(comment_text(line));
                L.preamble_line.push_back(r.line);
            }
            std::string_view t = trim(line);
            if (t.front() == '#') {
                hash_line = t;
                hash_no = r.line;
            } else {
                hash_no = 0;
            }
            continue;
        }
        // First non-comment line: a header or the first data row.
        char delim = detect_delimiter(line);
        check_width(line, delim, at(path, r.line));
        std::vector<std::string> cells = split_header(line, delim);
        if (all_names(cells)) {
            L.header_line = r.line;
            std::string_view header_text = line;
            // Find the first data row.
            while (true) {
                line_start = r.p;
                if (!r.next(line))
                    throw InputError(at(path, L.header_line),
                                     "header only: expected rows of numbers after the header line");
                if (blank_line(line) || comment_line(line)) continue;
                break;
            }
            L.delim = detect_delimiter(line);
            check_width(line, L.delim, at(path, r.line));
            check_width(header_text, L.delim, at(path, L.header_line));
            L.header = split_header(header_text, L.delim);
        } else {
            L.delim = delim;
            if (hash_no != 0) {
                check_width(hash_line, delim, at(path, hash_no));
                auto h = split_header(hash_line, delim);
                std::vector<std::string_view> dc;
                split_cells(line, delim, dc);
                // "# sample_rate=100" over one column of numbers is a statement, not a header.
                const bool states_rate =
                    rate_from_comments({{hash_no, comment_text(hash_line)}}).hz.has_value();
                if (h.size() == dc.size() && all_names(h) && !states_rate) {
                    L.header = std::move(h);
                    L.header_line = hash_no;
                }
            }
        }
        L.first_data = line_start;
        L.first_data_line = r.line;
        std::vector<std::string_view> dc;
        split_cells(line, L.delim, dc);
        L.ncols = dc.size();
        for (auto c : dc) L.first_cells.emplace_back(c);
        if (!L.header.empty() && L.header.size() != L.ncols)
            throw InputError(at(path, L.header_line),
                             "the header has " + std::to_string(L.header.size()) +
                                 " names but the first data row (line " +
                                 std::to_string(L.first_data_line) + ") has " +
                                 std::to_string(L.ncols) + " cells");
        for (auto& h : L.header) h = utf8_or_latin1(h);
        if (L.delim == ';') {
            // Semicolon files often use a decimal comma ("0,125;1,5").
            bool comma = false, dot_ok = true;
            for (auto c : dc) {
                double v;
                if (c.find(',') != std::string_view::npos) comma = true;
                if (parse_number(c, v) != NumberStatus::Ok) dot_ok = false;
            }
            if (comma && !dot_ok) L.decimal_point = ',';
        }
        return L;
    }
    throw InputError(path, any_comment ? "no data: the file has only comments and blank lines"
                                       : "empty file: expected rows of numbers");
}

}   // namespace gp::textio
