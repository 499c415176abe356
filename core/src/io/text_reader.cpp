// Text recordings: CSV / TSV / semicolon / whitespace, optional header, comments.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/huge_pages.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/input_source.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/recording/sensor_columns.hpp"
#include "gyroprint/recording/timestamp_check.hpp"
#include "comment_rate.hpp"
#include "import_profile_rules.hpp"
#include "text_format.hpp"

namespace gp {
namespace {
using namespace textio;

struct LineReader {
    const char* p;
    const char* end;
    std::size_t line = 0; // number of the line last returned (1-based)
    char eol = '\n';      // '\r' for a file whose lines end in CR alone (classic Mac OS)

    bool next(std::string_view& out) {
        if (p >= end) return false;
        const char* nl = static_cast<const char*>(std::memchr(p, eol, static_cast<std::size_t>(end - p)));
        const char* e = nl ? nl : end;
        out = std::string_view(p, static_cast<std::size_t>(e - p));
        if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
        p = nl ? nl + 1 : end;
        ++line;
        return true;
    }
};

std::string at(const std::string& path, std::size_t line) { return path + ":" + std::to_string(line); }

// Header cells; with whitespace delimiters a "[unit]" or "(unit)" token belongs to the name before it.
std::vector<std::string> split_header(std::string_view line, char delim) {
    std::string_view l = trim(line);
    while (!l.empty() && l.front() == '#') l = trim(l.substr(1));
    std::vector<std::string_view> cells;
    split_cells(l, delim, cells);
    std::vector<std::string> out;
    for (auto c : cells) {
        if (delim == kWhitespace && !out.empty() && !c.empty() && (c.front() == '[' || c.front() == '(')) {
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
    const std::size_t n = cells.size() >= 2 && cells.back().empty() ? cells.size() - 1 : cells.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::string& c = cells[i];
        double v;
        if (c.empty() || parse_number(c, v) != NumberStatus::NotNumber) return false;
        auto s = lower(c);
        if (s == "nan" || s == "inf" || s == "-inf" || s == "+inf" || s == "-nan") return false;
    }
    return true;
}

// Where the data starts and how it is laid out.
struct Layout {
    const char* begin = nullptr;       // after the BOM
    const char* end = nullptr;
    char delim = ',';
    char decimal_point = '.';
    char eol = '\n';
    std::vector<std::string> header;   // empty = no header
    std::size_t header_line = 0;
    const char* first_data = nullptr;  // start of the first data line
    std::size_t first_data_line = 0;
    std::size_t ncols = 0;
    std::vector<std::string> first_cells;
    std::vector<std::string> preamble; // comment lines before the data, without '#' / '//'
    std::vector<std::size_t> preamble_line; // their line numbers
};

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
        throw InputError(where, "the line has " + std::to_string(cells) + " cells (" + std::to_string(line.size()) +
                                    " bytes); at most " + std::to_string(kMaxColumns) +
                                    " columns are read (a file without line ends, or not a table?)");
}

std::string comment_text(std::string_view line) {
    std::string_view t = trim(line);
    if (!t.empty() && t.front() == '#') t.remove_prefix(1);
    else if (t.size() >= 2 && t[0] == '/' && t[1] == '/') t.remove_prefix(2);
    return std::string(trim(t));
}

Layout analyze(const MappedFile& f, const std::string& path) {
    Layout L;
    const char* d = f.data();
    std::size_t n = f.size();
    if (n >= 2 && ((static_cast<unsigned char>(d[0]) == 0xFF && static_cast<unsigned char>(d[1]) == 0xFE) ||
                   (static_cast<unsigned char>(d[0]) == 0xFE && static_cast<unsigned char>(d[1]) == 0xFF)))
        throw InputError(path, "not a text file (binary or UTF-16); expected UTF-8 or ASCII text");
    if (n > 0 && std::memchr(d, 0, n) != nullptr)
        throw InputError(path, "not a text file (binary or UTF-16): it contains NUL bytes");
    if (n >= 3 && static_cast<unsigned char>(d[0]) == 0xEF && static_cast<unsigned char>(d[1]) == 0xBB &&
        static_cast<unsigned char>(d[2]) == 0xBF) {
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
                const bool states_rate = rate_from_comments({{hash_no, comment_text(hash_line)}}).hz.has_value();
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
                             "the header has " + std::to_string(L.header.size()) + " names but the first data row (line " +
                                 std::to_string(L.first_data_line) + ") has " + std::to_string(L.ncols) + " cells");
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

bool all_digits(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string column_label(const Layout& L, std::size_t c) {
    std::string s = "column " + std::to_string(c + 1);
    if (!L.header.empty()) s += " (" + quote(L.header[c]) + ")";
    return s;
}

// Resolves a column given by header name or 1-based index.
std::size_t resolve_column(const Layout& L, const std::string& path, const std::string& spec, const char* what) {
    if (all_digits(spec)) {
        std::size_t idx = 0;
        std::from_chars(spec.data(), spec.data() + spec.size(), idx);
        if (idx < 1 || idx > L.ncols)
            throw InputError(path, std::string(what) + " " + spec + " does not exist: the file has " +
                                       std::to_string(L.ncols) + " columns (numbered from 1)");
        return idx - 1;
    }
    std::string listing;
    for (std::size_t c = 0; c < L.header.size() && listing.size() < 2000; ++c) listing += (c ? ", " : "") + quote(L.header[c]);
    if (L.header.empty())
        throw InputError(path, std::string(what) + " \"" + spec +
                                   "\" cannot be found: the file has no header; give a column number (1-" +
                                   std::to_string(L.ncols) + ")");
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t c = 0; c < L.header.size(); ++c) {
            HeaderName h = analyze_header(L.header[c]);
            if (pass == 0 && (h.full == spec || h.name == spec)) return c;
            if (pass == 1 && (lower(h.full) == lower(spec) || lower(h.name) == lower(spec))) return c;
        }
    }
    throw InputError(path, std::string("no ") + what + " named \"" + spec + "\"; the columns are " + listing);
}

struct Plan {
    int time = -1;
    std::vector<std::size_t> channels;
    std::vector<std::string> names;
    std::vector<RateUnit> units;
    std::vector<AccelUnit> accel_units;  // per channel, when reading accelerometers
    TimeUnit time_unit = TimeUnit::Seconds;
    bool time_unit_stated = false;  // by the header, a profile or the options (else seconds by default)
    double time_scale_s = 0;   // seconds per time unit set by a profile (0 = to_seconds(time_unit))
    double wrap = 0;           // counter modulus of the profile's time column (0 = none)
    std::vector<std::string> skipped;
};

// The accelerometer channels: the chosen columns, else every numeric accelerometer column.
void plan_accelerometers(Plan& P, const Layout& L, const std::string& path, const ReadOptions& opts,
                         const std::vector<bool>& accel) {
    const std::string hwhere = L.header.empty() ? path : at(path, L.header_line);
    for (const auto& spec : opts.columns) P.channels.push_back(resolve_column(L, path, spec, "column"));
    if (opts.columns.empty())
        for (std::size_t c = 0; c < L.ncols; ++c) {
            double v;
            if (accel[c] && static_cast<int>(c) != P.time &&
                parse_number(L.first_cells[c], v, L.decimal_point) != NumberStatus::NotNumber)
                P.channels.push_back(c);
        }
    if (P.channels.empty())
        throw InputError(hwhere, "no accelerometer column found (expected names such as Accel_X, acc_x, a_RS_S_x, or "
                                 "a unit g, mg, ug or m/s^2 in the header)");
    for (std::size_t c : P.channels) {
        const HeaderName h = L.header.empty() ? HeaderName{} : analyze_header(L.header[c]);
        std::optional<AccelUnit> unit = opts.accel_unit;
        if (!unit && !h.unit.empty()) {
            unit = parse_accel_unit(h.unit);
            if (!unit)
                throw InputError(hwhere, "unit \"" + h.unit + "\" in the header of " + column_label(L, c) +
                                             " is not an acceleration; expected g, mg, ug or m/s^2");
        }
        if (!unit)
            throw InputError(hwhere, column_label(L, c) + " states no acceleration unit; set the accelerometer unit "
                                                          "(g, mg, ug or m/s^2)");
        P.names.push_back(h.name.empty() ? "column " + std::to_string(c + 1) : h.name);
        P.units.push_back(RateUnit::RadPerSec);  // unused: the samples become m/s^2
        P.accel_units.push_back(*unit);
    }
}

Plan make_plan(const Layout& L, const std::string& path, const ReadOptions& opts, const ProfilePlan* prof) {
    Plan P;
    const std::string hwhere = L.header.empty() ? path : at(path, L.header_line);
    if (opts.time_column) {
        if (lower(*opts.time_column) != "none" && !opts.time_column->empty())
            P.time = static_cast<int>(resolve_column(L, path, *opts.time_column, "time column"));
    } else if (prof) {
        P.time = prof->time;
        P.time_scale_s = prof->time_scale_s;
        P.wrap = prof->wrap;
    } else {
        for (std::size_t c = 0; c < L.header.size(); ++c)
            if (is_time_name(analyze_header(L.header[c]))) {
                P.time = static_cast<int>(c);
                break;
            }
    }
    if (P.time >= 0) {
        if (opts.time_unit) {
            P.time_unit = *opts.time_unit;
            P.time_unit_stated = true;
            P.time_scale_s = 0;
            P.wrap = 0;
        } else if (P.time_scale_s > 0) {
            P.time_unit_stated = true;  // the profile's unit
        } else if (!L.header.empty()) {
            HeaderName h = analyze_header(L.header[static_cast<std::size_t>(P.time)]);
            if (!h.unit.empty()) {
                auto u = parse_time_unit(h.unit);
                if (!u)
                    throw InputError(hwhere, "unknown time unit " + quote(h.unit) + " in the header of " +
                                                 column_label(L, static_cast<std::size_t>(P.time)) +
                                                 "; expected s, ms, us or ns (or set the time unit)");
                P.time_unit = *u;
                P.time_unit_stated = true;
            } else if (auto u2 = parse_time_unit(h.suffix_unit)) {
                P.time_unit = *u2;
                P.time_unit_stated = true;
            }
        }
    }
    // Accelerometer columns, by name (Accel_X, acc_x, a_RS_S_x, ax/ay/az) or by unit (g, m/s^2).
    std::vector<bool> accel(L.ncols, false);
    if (!L.header.empty()) {
        std::vector<std::string> names;
        for (const auto& cell : L.header) names.push_back(analyze_header(cell).name);
        accel = accelerometer_names(names);
        for (std::size_t c = 0; c < L.ncols; ++c)
            if (is_acceleration_unit(analyze_header(L.header[c]).unit)) accel[c] = true;
    }
    auto accel_reason = [&](std::size_t c) {
        const HeaderName h = analyze_header(L.header[c]);
        return is_acceleration_unit(h.unit) ? "an accelerometer column (unit " + quote(h.unit) + ")"
                                            : std::string("an accelerometer column (by its name)");
    };
    if (opts.accelerometers) {
        plan_accelerometers(P, L, path, opts, accel);
        return P;
    }
    if (!opts.columns.empty()) {
        for (const auto& spec : opts.columns) {
            const std::size_t c = resolve_column(L, path, spec, "column");
            if (static_cast<int>(c) == P.time)
                throw InputError(path, "the chosen column " + quote(spec) + " is the time column, " + column_label(L, c) +
                                           "; it cannot be analysed as an angular rate: choose a gyro column");
            if (accel[c] && !(prof && c < prof->columns.size() && prof->columns[c].gyro))
                P.skipped.push_back(column_label(L, c) + " looks like " + accel_reason(c) +
                                    "; it is read as an angular rate because it was chosen");
            P.channels.push_back(c);
        }
    } else if (prof) {
        // The profile's gyro columns; everything else (accelerometer, magnetometer, counters,
        // orientation) is ignored without a warning.
        for (std::size_t c : prof->gyro)
            if (static_cast<int>(c) != P.time) P.channels.push_back(c);
    } else {
        for (std::size_t c = 0; c < L.ncols; ++c) {
            if (static_cast<int>(c) == P.time) continue;
            double v;
            const NumberStatus first = parse_number(L.first_cells[c], v, L.decimal_point);
            if (first == NumberStatus::NotNumber) continue;
            // The empty column after a delimiter that ends every line.
            if (first == NumberStatus::Empty && c + 1 == L.ncols && c > 0 && (L.header.empty() || L.header[c].empty())) continue;
            if (accel[c]) {
                P.skipped.push_back("skipped " + column_label(L, c) + ": " + accel_reason(c) + ", not a gyro axis");
                continue;
            }
            if (!L.header.empty() && !opts.unit) {
                // Columns whose header names a unit that is not an angular rate (EuRoC's
                // accelerometer "a_RS_S_x [m s^-2]") are not gyro channels.
                HeaderName h = analyze_header(L.header[c]);
                if (!h.unit.empty() && !parse_rate_unit(h.unit)) {
                    P.skipped.push_back("skipped " + column_label(L, c) + ": its unit " + quote(h.unit) +
                                        " is not an angular rate");
                    continue;
                }
            }
            P.channels.push_back(c);
        }
        if (P.channels.empty())
            throw InputError(at(path, L.first_data_line),
                             P.skipped.empty() ? "no numeric rate column found (expected a column of numbers"
                                                 " besides the time column)"
                             : std::all_of(accel.begin(), accel.end(), [](bool a) { return !a; })
                                 ? "no angular-rate column found (" + P.skipped.front() + "); choose columns or set the unit"
                                 : "no angular-rate column found (" + P.skipped.front() +
                                       "); choose the gyro columns");
    }
    for (std::size_t c : P.channels) {
        std::string name = "column " + std::to_string(c + 1);
        RateUnit unit = RateUnit::DegPerSec;
        if (prof && c < prof->columns.size() && prof->columns[c].gyro) {
            name = prof->columns[c].name;
            unit = prof->columns[c].unit;
        } else if (!L.header.empty()) {
            HeaderName h = analyze_header(L.header[c]);
            name = h.name.empty() ? name : h.name;
            std::optional<RateUnit> hu;
            if (!h.unit.empty()) {
                hu = parse_rate_unit(h.unit);
                if (!hu && !opts.unit)
                    throw InputError(hwhere, "unknown rate unit " + quote(h.unit) + " in the header of " +
                                                 column_label(L, c) + "; expected deg/s, rad/s or deg/h (or set the unit)");
            } else if (auto su = parse_rate_unit(h.suffix_unit)) {
                hu = su;
                name = h.stem;
            }
            if (hu) unit = *hu;
        }
        if (opts.unit) unit = *opts.unit;
        P.names.push_back(name);
        P.units.push_back(unit);
    }
    return P;
}

[[noreturn]] void cell_error(const std::string& path, std::size_t line, const Layout& L, std::size_t c,
                             NumberStatus st, std::string_view cell) {
    std::string col = column_label(L, c);
    switch (st) {
    case NumberStatus::Empty:
        throw InputError(at(path, line), "expected a number in " + col + ", found an empty cell");
    case NumberStatus::NonFinite:
        throw InputError(at(path, line), "expected a finite number in " + col + ", found " + quote(cell) +
                                             " (NaN and infinity are not accepted)");
    case NumberStatus::OutOfRange:
        throw InputError(at(path, line), "number " + quote(cell) + " in " + col + " is out of range for a double");
    default:
        throw InputError(at(path, line), "expected a number in " + col + ", found " + quote(cell));
    }
}


Recording parse_text_recording(MappedFile& file, const std::string& path, const ReadOptions& opts,
                               const Progress* progress) {
    Layout L = analyze(file, path);
    check_cancel(progress);
    const std::string hwhere = L.header.empty() ? path : at(path, L.header_line);
    ImportProfile profile = opts.profile == ImportProfile::Auto ? detect_profile(L.header, L.preamble) : opts.profile;
    std::optional<ProfilePlan> prof;
    if (profile != ImportProfile::Generic)
        prof = plan_profile(profile, L.header, L.preamble, hwhere, opts.rate_hz);
    Plan P = make_plan(L, path, opts, prof ? &*prof : nullptr);
    // Xsens PacketCounter next to another time column: read too, for dropped packets.
    const int counter = prof && prof->counter >= 0 && prof->counter != P.time &&
                                std::find(P.channels.begin(), P.channels.end(),
                                          static_cast<std::size_t>(prof->counter)) == P.channels.end()
                            ? prof->counter
                            : -1;

    const std::size_t nch = P.channels.size();
    std::vector<int> colmap(L.ncols, -2);
    for (std::size_t k = 0; k < nch; ++k) colmap[P.channels[k]] = static_cast<int>(k);
    if (P.time >= 0) colmap[static_cast<std::size_t>(P.time)] = -1;
    if (counter >= 0) colmap[static_cast<std::size_t>(counter)] = -3;
    std::vector<double> counts;

    std::vector<std::vector<double>> data(nch);
    std::vector<double> times;
    {
        // Reserve from the length of the first data line.
        const char* nl = static_cast<const char*>(std::memchr(L.first_data, L.eol, static_cast<std::size_t>(L.end - L.first_data)));
        std::size_t len = (nl ? static_cast<std::size_t>(nl - L.first_data) : 16) + 1;
        std::size_t est = static_cast<std::size_t>(L.end - L.first_data) / std::max<std::size_t>(len, 2) + 16;
        est = std::min<std::size_t>(est + est / 8, std::size_t(1) << 31);
        for (auto& v : data) {
            v.reserve(est);
            advise_huge_pages(v.data(), est * sizeof(double));
        }
        if (P.time >= 0) {
            times.reserve(est);
            advise_huge_pages(times.data(), est * sizeof(double));
        }
    }

    // Line numbers of samples: (sample index, file line) whenever the run of data lines restarts.
    std::vector<std::pair<std::size_t, std::size_t>> anchors;
    bool restart = true;
    bool t0_set = false, t0_is_int = false;
    long long t0_int = 0;
    double t0 = 0;

    LineReader r{L.first_data, L.end, L.first_data_line - 1, L.eol};
    const char* last_report = L.first_data;
    const double total = static_cast<double>(L.end - L.begin);
    const char delim = L.delim;
    const char dp = L.decimal_point;
    std::string_view line;
    std::size_t samples = 0;
    report(progress, "Loading", 0.0);
    while (r.next(line)) {
        // Every 256 KiB (~2 ms of parsing): cancel is noticed quickly, reports stay cheap.
        if (static_cast<std::size_t>(r.p - last_report) > (std::size_t(1) << 18)) {
            file.release_before(last_report);  // lines before the previous report are parsed
            last_report = r.p;
            check_cancel(progress);
            report(progress, "Loading", static_cast<double>(r.p - L.begin) / total);
        }
        if (line.empty() || blank_line(line) || comment_line(line)) {
            restart = true;
            continue;
        }
        if (restart) {
            anchors.emplace_back(samples, r.line);
            restart = false;
        }
        std::size_t c = 0;
        const char* p = line.data();
        const char* e = p + line.size();
        while (true) {
            // Next cell [b, q).
            const char* b;
            const char* q;
            bool last_cell = false;
            if (delim == kWhitespace) {
                while (p < e && is_blank(*p)) ++p;
                if (p >= e) break;
                b = p;
                while (p < e && !is_blank(*p)) ++p;
                q = p;
            } else {
                b = p;
                const char* m = static_cast<const char*>(std::memchr(p, delim, static_cast<std::size_t>(e - p)));
                q = m ? m : e;
                p = m ? m + 1 : e;
                last_cell = (m == nullptr);
                while (b < q && is_blank(*b)) ++b;
                while (q > b && is_blank(q[-1])) --q;
            }
            if (q - b >= 2 && *b == '"' && q[-1] == '"') {
                ++b;
                --q;
            }
            if (c < L.ncols) {
                const int role = colmap[c];
                if (role >= 0) {
                    double v;
                    NumberStatus st = parse_number(std::string_view(b, static_cast<std::size_t>(q - b)), v, dp);
                    if (st != NumberStatus::Ok)
                        cell_error(path, r.line, L, c, st, std::string_view(b, static_cast<std::size_t>(q - b)));
                    data[static_cast<std::size_t>(role)].push_back(v);
                } else if (role == -1) {
                    const char* tb = b;
                    if (tb < q && *tb == '+') ++tb;
                    long long iv;
                    auto ir = std::from_chars(tb, q, iv);
                    double tv;
                    if (ir.ec == std::errc() && ir.ptr == q && tb < q && *tb != '+') {
                        if (!t0_set) {
                            t0_set = t0_is_int = true;
                            t0_int = iv;
                            t0 = static_cast<double>(iv);
                        }
                        tv = t0_is_int ? static_cast<double>(static_cast<long long>(static_cast<unsigned long long>(iv) - static_cast<unsigned long long>(t0_int)))
                                       : static_cast<double>(iv) - t0;
                    } else {
                        double dv;
                        NumberStatus st = parse_number(std::string_view(b, static_cast<std::size_t>(q - b)), dv, dp);
                        if (st != NumberStatus::Ok)
                            cell_error(path, r.line, L, c, st, std::string_view(b, static_cast<std::size_t>(q - b)));
                        if (!t0_set) {
                            t0_set = true;
                            t0 = dv;
                        }
                        tv = dv - t0;
                    }
                    times.push_back(tv);
                } else if (role == -3) {
                    double v;
                    NumberStatus st = parse_number(std::string_view(b, static_cast<std::size_t>(q - b)), v, dp);
                    if (st != NumberStatus::Ok)
                        cell_error(path, r.line, L, c, st, std::string_view(b, static_cast<std::size_t>(q - b)));
                    counts.push_back(v);
                }
            }
            ++c;
            if (last_cell) break;
        }
        if (c != L.ncols) {
            throw InputError(at(path, r.line), "expected " + std::to_string(L.ncols) +
                                                   " cells as in the first data row (line " +
                                                   std::to_string(L.first_data_line) + "), found " + std::to_string(c));
        }
        ++samples;
    }
    check_cancel(progress);

    auto line_of = [&](std::size_t i) {
        auto it = std::upper_bound(anchors.begin(), anchors.end(), std::make_pair(i, ~std::size_t(0)));
        if (it == anchors.begin()) return L.first_data_line;
        --it;
        return it->second + (i - it->first);
    };
    auto where_of = [&](std::size_t i) { return at(path, line_of(std::min(i, samples ? samples - 1 : 0))); };

    if (samples < 2)
        throw InputError(where_of(0), "expected at least 2 samples, found " + std::to_string(samples));

    Recording rec;
    rec.source = path;
    rec.label = !opts.label.empty()            ? opts.label
                : prof && !prof->label.empty() ? prof->label
                                               : std::filesystem::path(path).stem().string();
    rec.detected_profile = std::string(profile_name(profile));
    // Dropped packets: jumps of the Xsens PacketCounter (uint16, wraps at 65536).
    std::size_t dropped = 0, first_drop = 0;
    auto count_drops = [&](const std::vector<double>& v) {
        for (std::size_t i = 1; i < v.size(); ++i)
            if (v[i] - v[i - 1] > 1.5) {
                if (dropped == 0) first_drop = i;
                dropped += static_cast<std::size_t>(std::min(v[i] - v[i - 1] - 1, 1e15));
            }
    };
    if (counter >= 0) {
        const double c0 = counts.front();
        for (double& v : counts) v -= c0;
        unwrap_counter(counts, 65536.0);
        count_drops(counts);
    }
    if (P.time >= 0) {
        if (P.wrap > 0) unwrap_counter(times, P.wrap);
        if (prof && P.time == prof->counter && P.wrap > 0) count_drops(times);
        const double f = P.time_scale_s > 0 ? P.time_scale_s : to_seconds(P.time_unit);
        if (f != 1.0)
            for (double& t : times) t *= f;
        std::vector<std::vector<double>*> chp;
        for (auto& v : data) chp.push_back(&v);
        TimestampCheckOptions to;
        to.gaps = opts.gaps;
        const std::string drops = dropped == 0 ? std::string()
                                               : "the PacketCounter shows " + std::to_string(dropped) +
                                                     " dropped packets, the first before " + where_of(first_drop);
        check_cancel(progress);  // the checks below take ~0.5 s on 1e8 samples
        try {
            rec.timing = check_timestamps(times, chp, to, where_of);
        } catch (const InputError& e) {
            if (drops.empty() || e.detail().rfind("gap of", 0) != 0) throw;
            throw InputError(e.where(), e.detail() + "; " + drops);
        }
        if (!drops.empty()) rec.timing.warnings.push_back(drops);
        rec.sample_rate_hz = 1.0 / rec.timing.median_dt_s;
        // Wrong time unit (epoch ns under "time [s]"); an explicit time unit or rate, or a
        // profile's documented unit, is the user's word.
        if (!opts.time_unit && !opts.rate_hz && P.time_scale_s == 0) {
            const std::string col = column_label(L, static_cast<std::size_t>(P.time));
            check_plausible_rate(rec.timing.median_dt_s, P.time_unit, hwhere, col);
            // No unit at all and an interval of 1 or more: seconds or milliseconds (or us)?
            if (!P.time_unit_stated) {
                const std::string name =
                    L.header.empty() ? std::string("time") : analyze_header(L.header[static_cast<std::size_t>(P.time)]).name;
                check_unitless_time(rec.timing.median_dt_s, hwhere, col, name);
            }
        }
        if (prof && prof->rate_hz && std::abs(rec.sample_rate_hz / *prof->rate_hz - 1) > 0.01) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "the %s column gives %.6g Hz but the preamble says %.6g Hz",
                          prof->time_name.c_str(), rec.sample_rate_hz, *prof->rate_hz);
            rec.timing.warnings.emplace_back(buf);
        }
    } else {
        if (dropped > 0)
            rec.timing.warnings.push_back("the PacketCounter shows " + std::to_string(dropped) +
                                          " dropped packets, the first before " + where_of(first_drop) +
                                          " (no time column: they are not filled)");
        // The rate: the caller's, else the profile's (Xsens Update Rate), else one stated in the
        // comments before the data; never a default (a silent 1 Hz made every tau 100 times
        // too long for a 100 Hz file).
        std::optional<double> rate = opts.rate_hz ? opts.rate_hz : prof ? prof->rate_hz : std::nullopt;
        if (!rate) {
            std::vector<CommentLine> comments;
            for (std::size_t i = 0; i < L.preamble.size(); ++i) comments.push_back({L.preamble_line[i], L.preamble[i]});
            const CommentRate cr = rate_from_comments(comments);
            if (!cr.conflicting.empty())
                throw NeedsOptionError(path, "the file has no time column and its comments state different sample rates: " +
                                                 cr.conflicting, "", NeedsOptionError::Option::SampleRate);
            if (!cr.hz)
                throw NeedsOptionError(path, "the file has no time column and states no sample rate",
                                       "add a time column, or a comment line such as \"# sample_rate: 100 Hz\" "
                                       "before the data",
                                       NeedsOptionError::Option::SampleRate);
            rate = cr.hz;
            rec.timing.rate_from_comment = "line " + std::to_string(cr.line) + ": " + quote(cr.text);
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.10g Hz", *cr.hz);
            rec.timing.warnings.push_back(std::string("no time column: the sample rate ") + buf +
                                          " is taken from the comments (" + rec.timing.rate_from_comment + ")" +
                                          "; an explicit sample rate overrides it");
        }
        if (!(*rate > 0) || !std::isfinite(*rate))
            throw InputError(path, "the sample rate must be a positive number of Hz");
        rec.sample_rate_hz = *rate;
    }
    for (std::size_t k = 0; k < nch; ++k) {
        Channel ch;
        ch.name = P.names[k];
        ch.unit = P.units[k];
        ch.samples = std::move(data[k]);
        if (k < P.accel_units.size()) {
            ch.accel_unit = P.accel_units[k];
            if (const double f = to_m_per_s2(P.accel_units[k]); f != 1.0)
                for (double& v : ch.samples) v *= f;
        }
        rec.channels.push_back(std::move(ch));
    }
    for (auto& w : P.skipped) rec.timing.warnings.push_back(std::move(w));
    check_cancel(progress);
    report(progress, "Loading", 1.0);
    return rec;
}

// Runs `parse` on the mapped `file`; when the file shrank meanwhile, whatever it returned or
// threw describes zero pages, not the file, so the shrinking is what is reported.
template <class Parse>
auto guarded(const MappedFile& file, const std::string& path, Parse&& parse) {
    const auto shrank = [&] {
        return InputError(path, "the file shrank while it was being read (from " + std::to_string(file.mapped_size()) +
                                    " bytes): another program is rewriting it; read it again when it is complete");
    };
    try {
        auto out = parse();
        if (file.truncated()) throw shrank();
        return out;
    } catch (const InputError&) {
        if (file.truncated()) throw shrank();
        throw;
    }
}

TextPreview preview_from(MappedFile& file, const std::string& path, int max_rows);

} // namespace

Recording read_text_recording(const std::string& path, const ReadOptions& opts, const Progress* progress) {
    check_cancel(progress);  // a queued load cancelled before it started
    MappedFile file(path);
    return guarded(file, path, [&] { return parse_text_recording(file, path, opts, progress); });
}

Recording read_text_recording_bytes(std::string bytes, const std::string& name, const ReadOptions& opts,
                                    const Progress* progress) {
    check_cancel(progress);
    MappedFile file(MappedFile::InMemory{}, std::move(bytes));
    return parse_text_recording(file, name, opts, progress);
}

ImportProfile detect_import_profile(const std::string& path) {
    MappedFile file(path, false);
    return guarded(file, path, [&] {
        Layout L = analyze(file, path);
        return detect_profile(L.header, L.preamble);
    });
}

TextPreview preview_text(const std::string& path, int max_rows) {
    // A bounded prefix, cut at a line end: a preview of a 2 GiB file (or of one 2 GiB line)
    // costs what its first rows cost.
    constexpr std::size_t kPreviewMiB = 16;   // a 10 MB header name still previews
    constexpr std::size_t kPreviewBytes = kPreviewMiB << 20;
    check_input_file_type(path);
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError(path, std::string("cannot open file: ") + std::strerror(errno));
    std::string head(kPreviewBytes + 1, '\0');
    const std::size_t got = std::fread(head.data(), 1, head.size(), f);
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) throw InputError(path, "cannot read file");
    head.resize(got);
    refuse_compressed_file(path, head);
    if (got > kPreviewBytes) {
        const std::size_t nl = head.rfind('\n', kPreviewBytes - 1);
        if (nl == std::string::npos)
            throw InputError(at(path, 1), "the first line is longer than " + std::to_string(kPreviewMiB) +
                                              " MiB: expected a header or a row of numbers");
        head.resize(nl + 1);
    }
    MappedFile file(MappedFile::InMemory{}, std::move(head));
    return preview_from(file, path, max_rows);
}

namespace {

TextPreview preview_from(MappedFile& file, const std::string& path, int max_rows) {
    Layout L = analyze(file, path);
    TextPreview pv;
    pv.header = L.header;
    pv.delimiter = L.delim == kWhitespace ? ' ' : L.delim;
    for (std::size_t c = 0; c < L.header.size(); ++c)
        if (is_time_name(analyze_header(L.header[c]))) {
            pv.time_column = static_cast<int>(c);
            break;
        }
    if (ImportProfile p = detect_profile(L.header, L.preamble); p != ImportProfile::Generic) {
        try {
            pv.time_column = plan_profile(p, L.header, L.preamble, path, std::nullopt).time;
        } catch (const InputError&) {
            // the reader will report it; the preview keeps the generic guess
        }
    }
    LineReader r{L.first_data, L.end, L.first_data_line - 1, L.eol};
    std::string_view line;
    std::vector<std::string_view> cells;
    while (static_cast<int>(pv.rows.size()) < max_rows && r.next(line)) {
        if (blank_line(line) || comment_line(line)) continue;
        split_cells(line, L.delim, cells);
        pv.rows.emplace_back(cells.begin(), cells.end());
    }
    return pv;
}

} // namespace

} // namespace gp
