// Which columns of a text recording are read as what (text_column_plan.hpp).
#include "text_column_plan.hpp"

#include <algorithm>
#include <charconv>

#include "gyroprint/common/error.hpp"
#include "gyroprint/recording/sensor_columns.hpp"

namespace gp::textio {
namespace {

bool all_digits(const std::string& s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}   // namespace

std::string column_label(const Layout& L, std::size_t c) {
    std::string s = "column " + std::to_string(c + 1);
    if (!L.header.empty()) s += " (" + quote(L.header[c]) + ")";
    return s;
}

namespace {

// Resolves a column given by header name or 1-based index.
std::size_t resolve_column(const Layout& L, const std::string& path, const std::string& spec,
                           const char* what) {
    if (all_digits(spec)) {
        std::size_t idx = 0;
        std::from_chars(spec.data(), spec.data() + spec.size(), idx);
        if (idx < 1 || idx > L.ncols)
            throw InputError(path, std::string(what) + " " + spec +
                                       " does not exist: the file has " + std::to_string(L.ncols) +
                                       " columns (numbered from 1)");
        return idx - 1;
    }
    std::string listing;
    for (std::size_t c = 0; c < L.header.size() && listing.size() < 2000; ++c)
        listing += (c ? ", " : "") + quote(L.header[c]);
    if (L.header.empty())
        throw InputError(
            path, std::string(what) + " \"" + spec +
                      "\" cannot be found: the file has no header; give a column number (1-" +
                      std::to_string(L.ncols) + ")");
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t c = 0; c < L.header.size(); ++c) {
            HeaderName h = analyze_header(L.header[c]);
            if (pass == 0 && (h.full == spec || h.name == spec)) return c;
            if (pass == 1 && (lower(h.full) == lower(spec) || lower(h.name) == lower(spec)))
                return c;
        }
    }
    throw InputError(
        path, std::string("no ") + what + " named \"" + spec + "\"; the columns are " + listing);
}

// The accelerometer channels: the chosen columns, else every numeric accelerometer column.
void plan_accelerometers(Plan& P, const Layout& L, const std::string& path, const ReadOptions& opts,
                         const std::vector<bool>& accel) {
    const std::string hwhere = L.header.empty() ? path : at(path, L.header_line);
    for (const auto& spec : opts.columns)
        P.channels.push_back(resolve_column(L, path, spec, "column"));
    if (opts.columns.empty())
        for (std::size_t c = 0; c < L.ncols; ++c) {
            double v;
            if (accel[c] && static_cast<int>(c) != P.time &&
                parse_number(L.first_cells[c], v, L.decimal_point) != NumberStatus::NotNumber)
                P.channels.push_back(c);
        }
    if (P.channels.empty())
        throw InputError(
            hwhere,
            "no accelerometer column found (expected names such as Accel_X, acc_x, a_RS_S_x, or "
            "a unit g, mg, ug or m/s^2 in the header)");
    for (std::size_t c : P.channels) {
        const HeaderName h = L.header.empty() ? HeaderName{} : analyze_header(L.header[c]);
        std::optional<AccelUnit> unit = opts.accel_unit;
        if (!unit && !h.unit.empty()) {
            unit = parse_accel_unit(h.unit);
            if (!unit)
                throw InputError(hwhere,
                                 "unit \"" + h.unit + "\" in the header of " + column_label(L, c) +
                                     " is not an acceleration; expected g, mg, ug or m/s^2");
        }
        if (!unit)
            throw InputError(hwhere, column_label(L, c) +
                                         " states no acceleration unit; set the accelerometer unit "
                                         "(g, mg, ug or m/s^2)");
        P.names.push_back(h.name.empty() ? "column " + std::to_string(c + 1) : h.name);
        P.units.push_back(RateUnit::RadPerSec);   // unused: the samples become m/s^2
        P.accel_units.push_back(*unit);
    }
}

}   // namespace

Plan make_plan(const Layout& L, const std::string& path, const ReadOptions& opts,
               const ProfilePlan* prof) {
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
            P.time_unit_stated = true;   // the profile's unit
        } else if (!L.header.empty()) {
            HeaderName h = analyze_header(L.header[static_cast<std::size_t>(P.time)]);
            if (!h.unit.empty()) {
                auto u = parse_time_unit(h.unit);
                if (!u)
                    throw InputError(hwhere,
                                     "unknown time unit " + quote(h.unit) + " in the header of " +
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
                throw InputError(
                    path, "the chosen column " + quote(spec) + " is the time column, " +
                              column_label(L, c) +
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
            if (first == NumberStatus::Empty && c + 1 == L.ncols && c > 0 &&
                (L.header.empty() || L.header[c].empty()))
                continue;
            if (accel[c]) {
                P.skipped.push_back("skipped " + column_label(L, c) + ": " + accel_reason(c) +
                                    ", not a gyro axis");
                continue;
            }
            if (!L.header.empty() && !opts.unit) {
                // Columns whose header names a unit that is not an angular rate (EuRoC's
                // accelerometer "a_RS_S_x [m s^-2]") are not gyro channels.
                HeaderName h = analyze_header(L.header[c]);
                if (!h.unit.empty() && !parse_rate_unit(h.unit)) {
                    P.skipped.push_back("skipped " + column_label(L, c) + ": its unit " +
                                        quote(h.unit) + " is not an angular rate");
                    continue;
                }
            }
            P.channels.push_back(c);
        }
        if (P.channels.empty())
            throw InputError(at(path, L.first_data_line),
                             P.skipped.empty()
                                 ? "no numeric rate column found (expected a column of numbers"
                                   " besides the time column)"
                             : std::all_of(accel.begin(), accel.end(), [](bool a) { return !a; })
                                 ? "no angular-rate column found (" + P.skipped.front() +
                                       "); choose columns or set the unit"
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
                    throw InputError(hwhere,
                                     "unknown rate unit " + quote(h.unit) + " in the header of " +
                                         column_label(L, c) +
                                         "; expected deg/s, rad/s or deg/h (or set the unit)");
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

}   // namespace gp::textio
