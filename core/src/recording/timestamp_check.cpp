#include "gyroprint/recording/timestamp_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "common/huge_pages.hpp"
#include "gyroprint/common/error.hpp"

namespace gp {
namespace {

std::string fmt_seconds(double s) {
    char buf[64];
    double a = std::fabs(s);
    if (a != 0 && a < 1e-6)
        std::snprintf(buf, sizeof buf, "%.6g ns", s * 1e9);
    else if (a != 0 && a < 1e-3)
        std::snprintf(buf, sizeof buf, "%.6g us", s * 1e6);
    else if (a != 0 && a < 1)
        std::snprintf(buf, sizeof buf, "%.6g ms", s * 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.9g s", s);
    return buf;
}

std::string fmt_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// Samples missing in a gap of dt at the median interval med, clamped so that the conversion
// to size_t stays defined for absurd gaps (1e300 s, or med of 1e-300 s).
std::size_t missing_samples(double dt, double med) {
    const double m = std::max(1.0, std::round(dt / med) - 1);
    return m < 1e15 ? static_cast<std::size_t>(m) : static_cast<std::size_t>(1e15);
}

const char* unit_word(TimeUnit u) {
    static const char* const names[] = {"seconds", "milliseconds", "microseconds", "nanoseconds"};
    return names[static_cast<int>(u)];
}

// The unit other than `declared` in which an interval written as `raw` gives a usual gyro rate
// (1 Hz .. 100 kHz), the one closest to 200 Hz; nullopt if none does.
std::optional<TimeUnit> usual_unit(double raw, TimeUnit declared) {
    std::optional<TimeUnit> out;
    double best = 1e300;
    for (TimeUnit u : {TimeUnit::Seconds, TimeUnit::Milliseconds, TimeUnit::Microseconds,
                       TimeUnit::Nanoseconds}) {
        const double r = 1.0 / (raw * to_seconds(u));
        if (u == declared || !(r >= 1.0 && r <= 1e5) || std::abs(std::log10(r / 200.0)) >= best)
            continue;
        best = std::abs(std::log10(r / 200.0));
        out = u;
    }
    return out;
}

}   // namespace

void check_plausible_rate(double median_dt_s, TimeUnit declared, const std::string& where,
                          const std::string& column) {
    if (!(median_dt_s > 0) || !std::isfinite(median_dt_s))
        return;   // check_timestamps reports these
    const double rate = 1.0 / median_dt_s;
    if (rate >= kMinPlausibleRateHz && rate <= kMaxPlausibleRateHz) return;
    const double raw = median_dt_s / to_seconds(declared);   // the interval as written in the file
    std::string hint =
        "; check the unit of the time column, or set the time unit or the sample rate";
    if (const auto u = usual_unit(raw, declared))
        hint = "; the values look like " + std::string(unit_word(*u)) + " (that would be " +
               fmt_number(1.0 / (raw * to_seconds(*u))) +
               " Hz): write the unit in the header, e.g. \"time [" + std::string(unit_name(*u)) +
               "]\", or set the time unit";
    throw InputError(where, "the time " +
                                (column.empty() ? std::string("values show") : column + " shows") +
                                " a median interval of " + fmt_number(raw) + " " +
                                std::string(unit_name(declared)) + " (" + fmt_number(rate) +
                                " Hz), implausible for a gyro recording (expected " +
                                fmt_number(kMinPlausibleRateHz) + " Hz to " +
                                fmt_number(kMaxPlausibleRateHz) + " Hz)" + hint);
}

void check_unitless_time(double median_dt_s, const std::string& where, const std::string& column,
                         const std::string& header_name) {
    if (!(median_dt_s >= 1) || !std::isfinite(median_dt_s) ||
        1.0 / median_dt_s < kMinPlausibleRateHz)
        return;
    // A median interval of 1 to 1000 always fits milliseconds or microseconds.
    const TimeUnit u = usual_unit(median_dt_s, TimeUnit::Seconds).value_or(TimeUnit::Milliseconds);
    const std::string likely(unit_name(u));
    const std::string other = ", in " + std::string(unit_word(u)) + " " +
                              fmt_number(1.0 / (median_dt_s * to_seconds(u))) + " Hz";
    const std::string alternative =
        header_name.empty() ? "give the time dataset a \"units\" attribute (s, ms, us or ns)"
                            : "write the unit in the header, e.g. \"" + header_name + " [" +
                                  likely + "]\" or \"" + header_name + " [s]\"";
    throw NeedsOptionError(
        where,
        (column.empty() ? std::string("the time values have") : "the time " + column + " has") +
            " no unit and a median interval of " + fmt_number(median_dt_s) +
            ", which fits more than one unit: in seconds that is " + fmt_number(1.0 / median_dt_s) +
            " Hz" + other,
        alternative, NeedsOptionError::Option::TimeUnit, likely);
}

double median_interval(const std::vector<double>& t) {
    if (t.size() < 2) return 0;
    std::vector<double> dt;
    dt.reserve(t.size() - 1);
    advise_huge_pages(dt.data(), (t.size() - 1) * sizeof(double));
    dt.resize(t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i) dt[i - 1] = t[i] - t[i - 1];
    auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
    std::nth_element(dt.begin(), mid, dt.end());
    double m = *mid;
    if (dt.size() % 2 == 0) {
        double lower = *std::max_element(dt.begin(), mid);
        m = 0.5 * (m + lower);
    }
    return m;
}

TimingReport check_timestamps(std::vector<double>& t,
                              const std::vector<std::vector<double>*>& channels,
                              const TimestampCheckOptions& opts,
                              const std::function<std::string(std::size_t)>& where_of) {
    const std::size_t n = t.size();
    for (auto* c : channels)
        if (c->size() != n)
            throw InputError(where_of(0), "internal error: time and rate columns differ in length");
    if (n < 2)
        throw InputError(where_of(0), "expected at least 2 samples, found " + std::to_string(n));

    // 1. Strictly increasing.
    for (std::size_t i = 1; i < n; ++i) {
        const double dt = t[i] - t[i - 1];
        if (!(dt > 0)) {
            if (dt == 0)
                throw InputError(
                    where_of(i),
                    "duplicated timestamp " + fmt_seconds(t[i]) +
                        " (same as the previous sample); expected increasing timestamps");
            throw InputError(where_of(i), "timestamp goes backwards (" + fmt_seconds(t[i] - t[0]) +
                                              " after the first sample, previous was " +
                                              fmt_seconds(t[i - 1] - t[0]) +
                                              "); expected increasing timestamps");
        }
    }

    TimingReport rep;
    rep.has_time_column = true;
    const double med = median_interval(t);
    rep.median_dt_s = med;
    const double limit = opts.gap_factor * med;

    // 2. Gaps and jitter.
    double sum2 = 0;
    std::size_t regular = 0, gaps = 0, missing = 0, first_gap = 0;
    for (std::size_t i = 1; i < n; ++i) {
        const double dt = t[i] - t[i - 1];
        if (dt > limit) {
            const auto m = missing_samples(dt, med);
            if (opts.gaps == GapPolicy::Error)
                throw InputError(where_of(i),
                                 "gap of " + fmt_seconds(dt) + " before this sample (about " +
                                     std::to_string(m) +
                                     " missing samples at the median interval " + fmt_seconds(med) +
                                     "); expected intervals up to " + fmt_number(opts.gap_factor) +
                                     " x median (gap interpolation can fill it)");
            if (gaps == 0) first_gap = i;
            ++gaps;
            missing =
                std::min<std::size_t>(missing + m, std::size_t(1) << 62);   // m <= 1e15: no wrap
            continue;
        }
        const double d = dt - med;
        sum2 += d * d;
        ++regular;
    }
    rep.jitter_rms_s = regular ? std::sqrt(sum2 / static_cast<double>(regular)) : 0.0;
    if (med > 0 && rep.jitter_rms_s / med > opts.jitter_warning) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "timestamp jitter is %.3g%% of the sample interval (rms %s)",
                      100.0 * rep.jitter_rms_s / med, fmt_seconds(rep.jitter_rms_s).c_str());
        rep.warnings.emplace_back(buf);
    }

    // 3. Fill gaps by linear interpolation.
    if (gaps > 0) {
        const std::string first_where = where_of(first_gap);
        // A gap longer than the recording itself (a clock jump, a wrong time unit) is not
        // something to fill: more than half of the result would be invented, and a 1e9 s jump
        // would ask for 1e11 samples.
        if (missing > n)
            throw InputError(
                first_where,
                "gaps totalling about " + std::to_string(missing) +
                    " missing samples, more than the " + std::to_string(n) +
                    " recorded; too long to interpolate (clock jump or wrong time unit?)");
        std::vector<double> nt;
        nt.reserve(n + missing);
        std::vector<std::vector<double>> nc(channels.size());
        for (auto& c : nc) c.reserve(n + missing);
        nt.push_back(t[0]);
        for (std::size_t k = 0; k < channels.size(); ++k) nc[k].push_back((*channels[k])[0]);
        for (std::size_t i = 1; i < n; ++i) {
            const double dt = t[i] - t[i - 1];
            if (dt > limit) {
                const auto m = missing_samples(dt, med);
                for (std::size_t j = 1; j <= m; ++j) {
                    const double f = static_cast<double>(j) / static_cast<double>(m + 1);
                    nt.push_back(t[i - 1] + f * dt);
                    for (std::size_t k = 0; k < channels.size(); ++k) {
                        const auto& c = *channels[k];
                        nc[k].push_back(c[i - 1] + f * (c[i] - c[i - 1]));
                    }
                }
            }
            nt.push_back(t[i]);
            for (std::size_t k = 0; k < channels.size(); ++k) nc[k].push_back((*channels[k])[i]);
        }
        t.swap(nt);
        for (std::size_t k = 0; k < channels.size(); ++k) channels[k]->swap(nc[k]);
        rep.gaps_filled = missing;
        rep.warnings.push_back("filled " + std::to_string(gaps) + (gaps == 1 ? " gap" : " gaps") +
                               " with " + std::to_string(missing) +
                               " linearly interpolated samples (first gap at " + first_where + ")");
    }
    return rep;
}

}   // namespace gp
