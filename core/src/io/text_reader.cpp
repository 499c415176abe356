// Text recordings: CSV / TSV / semicolon / whitespace, optional header, comments.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/huge_pages.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/recording/timestamp_check.hpp"
#include "comment_rate.hpp"
#include "import_profile_rules.hpp"
#include "text_column_plan.hpp"
#include "text_format.hpp"
#include "text_layout.hpp"

namespace gp {
namespace {
using namespace textio;

[[noreturn]] void cell_error(const std::string& path, std::size_t line, const Layout& L,
                             std::size_t c, NumberStatus st, std::string_view cell) {
    std::string col = column_label(L, c);
    switch (st) {
        case NumberStatus::Empty:
            throw InputError(at(path, line),
                             "expected a number in " + col + ", found an empty cell");
        case NumberStatus::NonFinite:
            throw InputError(at(path, line), "expected a finite number in " + col + ", found " +
                                                 quote(cell) +
                                                 " (NaN and infinity are not accepted)");
        case NumberStatus::OutOfRange:
            throw InputError(at(path, line), "number " + quote(cell) + " in " + col +
                                                 " is out of range for a double");
        default:
            throw InputError(at(path, line),
                             "expected a number in " + col + ", found " + quote(cell));
    }
}

Recording parse_text_recording(MappedFile& file, const std::string& path, const ReadOptions& opts,
                               const Progress* progress) {
    Layout L = analyze(file, path);
    check_cancel(progress);
    const std::string hwhere = L.header.empty() ? path : at(path, L.header_line);
    ImportProfile profile =
        opts.profile == ImportProfile::Auto ? detect_profile(L.header, L.preamble) : opts.profile;
    std::optional<ProfilePlan> prof;
    if (profile != ImportProfile::Generic)
        prof = plan_profile(profile, L.header, L.preamble, hwhere, opts.rate_hz);
    Plan P = make_plan(L, path, opts, prof ? &*prof : nullptr);
    // Xsens PacketCounter next to another time column: read too, for dropped packets.
    const int counter =
        prof && prof->counter >= 0 && prof->counter != P.time &&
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
        const char* nl = static_cast<const char*>(
            std::memchr(L.first_data, L.eol, static_cast<std::size_t>(L.end - L.first_data)));
        std::size_t len = (nl ? static_cast<std::size_t>(nl - L.first_data) : 16) + 1;
        std::size_t est =
            static_cast<std::size_t>(L.end - L.first_data) / std::max<std::size_t>(len, 2) + 16;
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
            file.release_before(last_report);   // lines before the previous report are parsed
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
                const char* m = static_cast<const char*>(
                    std::memchr(p, delim, static_cast<std::size_t>(e - p)));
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
                    NumberStatus st =
                        parse_number(std::string_view(b, static_cast<std::size_t>(q - b)), v, dp);
                    if (st != NumberStatus::Ok)
                        cell_error(path, r.line, L, c, st,
                                   std::string_view(b, static_cast<std::size_t>(q - b)));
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
                        tv = t0_is_int ? static_cast<double>(static_cast<long long>(
                                             static_cast<unsigned long long>(iv) -
                                             static_cast<unsigned long long>(t0_int)))
                                       : static_cast<double>(iv) - t0;
                    } else {
                        double dv;
                        NumberStatus st = parse_number(
                            std::string_view(b, static_cast<std::size_t>(q - b)), dv, dp);
                        if (st != NumberStatus::Ok)
                            cell_error(path, r.line, L, c, st,
                                       std::string_view(b, static_cast<std::size_t>(q - b)));
                        if (!t0_set) {
                            t0_set = true;
                            t0 = dv;
                        }
                        tv = dv - t0;
                    }
                    times.push_back(tv);
                } else if (role == -3) {
                    double v;
                    NumberStatus st =
                        parse_number(std::string_view(b, static_cast<std::size_t>(q - b)), v, dp);
                    if (st != NumberStatus::Ok)
                        cell_error(path, r.line, L, c, st,
                                   std::string_view(b, static_cast<std::size_t>(q - b)));
                    counts.push_back(v);
                }
            }
            ++c;
            if (last_cell) break;
        }
        if (c != L.ncols) {
            throw InputError(at(path, r.line), "expected " + std::to_string(L.ncols) +
                                                   " cells as in the first data row (line " +
                                                   std::to_string(L.first_data_line) + "), found " +
                                                   std::to_string(c));
        }
        ++samples;
    }
    check_cancel(progress);

    auto line_of = [&](std::size_t i) {
        auto it =
            std::upper_bound(anchors.begin(), anchors.end(), std::make_pair(i, ~std::size_t(0)));
        if (it == anchors.begin()) return L.first_data_line;
        --it;
        return it->second + (i - it->first);
    };
    auto where_of = [&](std::size_t i) {
        return at(path, line_of(std::min(i, samples ? samples - 1 : 0)));
    };

    if (samples < 2)
        throw InputError(where_of(0),
                         "expected at least 2 samples, found " + std::to_string(samples));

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
        const std::string drops =
            dropped == 0 ? std::string()
                         : "the PacketCounter shows " + std::to_string(dropped) +
                               " dropped packets, the first before " + where_of(first_drop);
        check_cancel(progress);   // the checks below take ~0.5 s on 1e8 samples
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
                    L.header.empty()
                        ? std::string("time")
                        : analyze_header(L.header[static_cast<std::size_t>(P.time)]).name;
                check_unitless_time(rec.timing.median_dt_s, hwhere, col, name);
            }
        }
        if (prof && prof->rate_hz && std::abs(rec.sample_rate_hz / *prof->rate_hz - 1) > 0.01) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "the %s column gives %.6g Hz but the preamble says %.6g Hz",
                          prof->time_name.c_str(), rec.sample_rate_hz, *prof->rate_hz);
            rec.timing.warnings.emplace_back(buf);
        }
    } else {
        if (dropped > 0)
            rec.timing.warnings.push_back("the PacketCounter shows " + std::to_string(dropped) +
                                          " dropped packets, the first before " +
                                          where_of(first_drop) +
                                          " (no time column: they are not filled)");
        // The rate: the caller's, else the profile's (Xsens Update Rate), else one stated in the
        // comments before the data; never a default (a silent 1 Hz made every tau 100 times
        // too long for a 100 Hz file).
        std::optional<double> rate = opts.rate_hz ? opts.rate_hz
                                     : prof       ? prof->rate_hz
                                                  : std::nullopt;
        if (!rate) {
            std::vector<CommentLine> comments;
            for (std::size_t i = 0; i < L.preamble.size(); ++i)
                comments.push_back({L.preamble_line[i], L.preamble[i]});
            const CommentRate cr = rate_from_comments(comments);
            if (!cr.conflicting.empty())
                throw NeedsOptionError(
                    path,
                    "the file has no time column and its comments state different sample rates: " +
                        cr.conflicting,
                    "", NeedsOptionError::Option::SampleRate);
            if (!cr.hz)
                throw NeedsOptionError(
                    path, "the file has no time column and states no sample rate",
                    "add a time column, or a comment line such as \"# sample_rate: 100 Hz\" "
                    "before the data",
                    NeedsOptionError::Option::SampleRate);
            rate = cr.hz;
            rec.timing.rate_from_comment =
                "line " + std::to_string(cr.line) + ": " + quote(cr.text);
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.10g Hz", *cr.hz);
            rec.timing.warnings.push_back(std::string("no time column: the sample rate ") + buf +
                                          " is taken from the comments (" +
                                          rec.timing.rate_from_comment + ")" +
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
        return InputError(
            path,
            "the file shrank while it was being read (from " + std::to_string(file.mapped_size()) +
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

}   // namespace

Recording read_text_recording(const std::string& path, const ReadOptions& opts,
                              const Progress* progress) {
    check_cancel(progress);   // a queued load cancelled before it started
    MappedFile file(path);
    return guarded(file, path, [&] { return parse_text_recording(file, path, opts, progress); });
}

Recording read_text_recording_bytes(std::string bytes, const std::string& name,
                                    const ReadOptions& opts, const Progress* progress) {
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

}   // namespace gp
