// A sample rate stated in the comment lines before the data (comment_rate.hpp).
#include "comment_rate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "text_format.hpp"

namespace gp::textio {
namespace {

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Lower case without blanks, '_', '-' and '.': "Sample Rate" -> "samplerate".
std::string squeeze(std::string_view s) {
    std::string r;
    for (char c : lower(s))
        if (c != ' ' && c != '\t' && c != '_' && c != '-' && c != '.') r += c;
    return r;
}

// A number at s[i..) (digits, '.', exponent); its end in *end. nullopt if none.
std::optional<double> number_at(std::string_view s, std::size_t i, std::size_t* end) {
    std::size_t j = i;
    while (j < s.size() && (is_digit(s[j]) || s[j] == '.')) ++j;
    if (j < s.size() && (s[j] == 'e' || s[j] == 'E') && j + 1 < s.size() &&
        (is_digit(s[j + 1]) ||
         ((s[j + 1] == '-' || s[j + 1] == '+') && j + 2 < s.size() && is_digit(s[j + 2])))) {
        j += 2;
        while (j < s.size() && is_digit(s[j])) ++j;
    }
    if (j == i) return std::nullopt;
    double v = 0;
    if (parse_number(s.substr(i, j - i), v) != NumberStatus::Ok || !(v > 0) || !std::isfinite(v))
        return std::nullopt;
    *end = j;
    return v;
}

// "Hz" / "kHz" at s[i..) (after blanks), followed by a non-letter: the factor, else 0.
double hz_unit_at(std::string_view s, std::size_t i, std::size_t* end) {
    while (i < s.size() && is_blank(s[i])) ++i;
    const std::string rest = lower(s.substr(i, 4));
    double f = 0;
    std::size_t len = 0;
    if (rest.rfind("khz", 0) == 0)
        f = 1e3, len = 3;
    else if (rest.rfind("hz", 0) == 0)
        f = 1, len = 2;
    if (f == 0 || (i + len < s.size() && is_alpha(s[i + len]))) return 0;
    *end = i + len;
    return f;
}

bool rate_key(const std::string& k) {
    static const char* const keys[] = {"rate",
                                       "ratehz",
                                       "samplerate",
                                       "sampleratehz",
                                       "samplingrate",
                                       "samplingratehz",
                                       "samplingfrequency",
                                       "samplefrequency",
                                       "samplingfreq",
                                       "fs",
                                       "fshz",
                                       "odr",
                                       "outputrate",
                                       "outputdatarate",
                                       "datarate",
                                       "updaterate",
                                       "frequency",
                                       "freq",
                                       "imurate",
                                       "gyrorate"};
    return std::any_of(std::begin(keys), std::end(keys), [&](const char* x) { return k == x; });
}

// A clause about something else than the sampling: "low-pass 20 Hz", "bandwidth: 50 Hz".
bool about_filter(std::string_view clause) {
    const std::string l = lower(clause);
    for (const char* w : {"filter", "bandwidth", "cutoff", "cut-off", "low-pass", "lowpass",
                          "high-pass", "highpass", "notch", "lpf", "hpf", "dlpf", "resonan",
                          "vibrat", "dither", "excitation", "nyquist", "mains", "corner"})
        if (l.find(w) != std::string::npos) return true;
    return false;
}

void split_clauses(std::string_view s, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t b = 0;
    for (std::size_t i = 0; i <= s.size(); ++i) {
        if (i == s.size() || s[i] == ',' || s[i] == ';' || s[i] == '|' || s[i] == '(' ||
            s[i] == ')') {
            std::string_view c = trim(s.substr(b, i - b));
            if (!c.empty()) out.push_back(c);
            b = i + 1;
        }
    }
}

// "rate: 100", "sample_rate=100 Hz": the value, if the clause is such a statement.
std::optional<double> keyed_rate(std::string_view clause) {
    const std::size_t sep = clause.find_first_of(":=");
    if (sep == std::string_view::npos || !rate_key(squeeze(clause.substr(0, sep))))
        return std::nullopt;
    std::size_t i = sep + 1;
    while (i < clause.size() && is_blank(clause[i])) ++i;
    std::size_t end = 0;
    auto v = number_at(clause, i, &end);
    if (!v) return std::nullopt;
    std::size_t uend = end;
    double f = hz_unit_at(clause, end, &uend);
    if (f == 0) {
        f = 1;   // a bare number: Hz
        uend = end;
    }
    // Nothing but blanks may follow ("rate: 100 deg/s" is not a sample rate).
    if (!trim(clause.substr(uend)).empty()) return std::nullopt;
    return *v * f;
}

// Every "<number> Hz" / "<number> kHz" of a clause.
void free_rates(std::string_view clause, std::vector<double>& out) {
    if (about_filter(clause)) return;
    for (std::size_t i = 0; i < clause.size(); ++i) {
        if (!is_digit(clause[i]) || (i > 0 && (is_alpha(clause[i - 1]) || is_digit(clause[i - 1]) ||
                                               clause[i - 1] == '.' || clause[i - 1] == '_')))
            continue;
        std::size_t end = 0, uend = 0;
        auto v = number_at(clause, i, &end);
        if (!v) continue;
        if (double f = hz_unit_at(clause, end, &uend); f > 0) out.push_back(*v * f);
        i = end;
    }
}

struct Found {
    double hz;
    std::size_t index;   // into comments
    std::string_view clause;
};

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

}   // namespace

CommentRate rate_from_comments(const std::vector<CommentLine>& comments) {
    std::vector<Found> keyed, loose;
    std::vector<std::string_view> clauses;
    std::vector<double> values;
    for (std::size_t k = 0; k < comments.size(); ++k) {
        split_clauses(comments[k].text, clauses);
        for (auto c : clauses) {
            if (auto v = keyed_rate(c)) {
                keyed.push_back({*v, k, c});
                continue;
            }
            values.clear();
            free_rates(c, values);
            for (double v : values) loose.push_back({v, k, c});
        }
    }
    const std::vector<Found>& use = keyed.empty() ? loose : keyed;
    CommentRate r;
    if (use.empty()) return r;
    std::vector<Found> distinct;
    for (const auto& f : use)
        if (std::none_of(distinct.begin(), distinct.end(),
                         [&](const Found& d) { return same(d.hz, f.hz); }))
            distinct.push_back(f);
    if (distinct.size() == 1) {
        r.hz = distinct.front().hz;
        r.line = comments[distinct.front().index].line;
        r.text = std::string(distinct.front().clause);
        return r;
    }
    for (std::size_t i = 0; i < distinct.size() && i < 4; ++i)
        r.conflicting += (i ? ", " : "") + fmt(distinct[i].hz) + " Hz (line " +
                         std::to_string(comments[distinct[i].index].line) + ")";
    return r;
}

}   // namespace gp::textio
