// Reading a recording from an HDF5 file in this process (h5sandbox::read_in_process; the
// application runs it in the helper process, hdf5_internal.hpp): the dataset, its sample rate
// (attribute or time dataset), units and names (docs/hdf5-layout.md).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/gcc12_restrict.hpp"
#include "common/huge_pages.hpp"
#include "common/printable_text.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/recording/timestamp_check.hpp"
#include "io/hdf5_read_primitives.hpp"

namespace gp {
using namespace h5;
namespace {

struct VisitState {
    std::vector<std::string> candidates;
};

GP_GCC12_FALSE_RESTRICT_BEGIN
herr_t visit_cb(hid_t group, const char* name, const H5L_info_t* info, void* data) {
    if (info->type != H5L_TYPE_HARD) return 0;
    Handle o(H5Oopen(group, name, H5P_DEFAULT), H5Oclose);
    if (!o.ok() || H5Iget_type(o.get()) != H5I_DATASET) return 0;
    Handle t(H5Dget_type(o.get()), H5Tclose);
    H5T_class_t cls = H5Tget_class(t.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) return 0;
    Handle s(H5Dget_space(o.get()), H5Sclose);
    if (H5Sget_simple_extent_ndims(s.get()) != 1) return 0;
    std::string full = "/" + std::string(name);
    std::string b = base_of(full);
    std::string lb;
    for (char c : b) lb += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lb == "time" || lb == "t" || lb == "timestamp" || lb == "timestamps") return 0;
    static_cast<VisitState*>(data)->candidates.push_back(full);
    return 0;
}
GP_GCC12_FALSE_RESTRICT_END

std::string default_dataset(hid_t file, const std::string& path) {
    step("looking up dataset /recording/rate");
    if (link_exists(file, "/recording/rate")) return "/recording/rate";
    step("listing the datasets");
    VisitState st;
    if (H5Lvisit(file, H5_INDEX_NAME, H5_ITER_NATIVE, visit_cb, &st) < 0)
        throw InputError(path, "cannot list the datasets (file truncated or corrupt)");
    if (st.candidates.size() == 1) return st.candidates.front();
    if (st.candidates.empty())
        throw InputError(path,
                         "no 1-D numeric dataset found; expected Gyroprint's /recording/rate or "
                         "name the dataset");
    std::string list;
    for (const auto& c : st.candidates) list += (list.empty() ? "" : ", ") + c;
    throw InputError(path,
                     "several 1-D datasets (" + list + "); choose one with the dataset option");
}

void check_finite(const std::vector<double>& v, const std::string& w, const std::string& col) {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            throw InputError(w, "expected finite numbers, found " +
                                    std::string(std::isnan(v[i]) ? "NaN" : "infinity") +
                                    " at row " + std::to_string(i) + col);
}

// CF packing (NetCDF's convention, also h5netcdf and many loggers): the stored values are
// raw counts and value = raw * scale_factor + add_offset. Ignoring it gives numbers off by the
// scale (int16 counts read as deg/s), so it is applied, or the file refused when the
// attributes are not one finite number each.
void apply_cf_packing(hid_t obj, std::vector<std::vector<double>>& cols, const std::string& w) {
    auto factor = [&](const char* name, double fallback) {
        if (H5Aexists(obj, name) <= 0) return fallback;
        const std::optional<double> v = attr_number(obj, name);
        if (!v || !std::isfinite(*v))
            throw InputError(w, std::string("the attribute ") + name +
                                    " must be one finite number (CF packing: value = raw * "
                                    "scale_factor + add_offset)");
        return *v;
    };
    const double scale = factor("scale_factor", 1.0), offset = factor("add_offset", 0.0);
    if (scale == 0)
        throw InputError(w, "the attribute scale_factor is 0: every value would be add_offset");
    if (scale == 1.0 && offset == 0.0) return;
    for (auto& c : cols)
        for (double& x : c) x = x * scale + offset;
}

}   // namespace

Recording h5sandbox::read_in_process(const std::string& path, const ReadOptions& opts,
                                     const Hooks* hooks) {
    std::lock_guard lock(h5_mutex());
    HookScope hook_scope(hooks);
    Handle f = open_file(path);
    const hid_t file = f.get();
    step("looking up /gyroprint");
    if (link_exists(file, "/gyroprint")) {
        Handle g(H5Oopen(file, "/gyroprint", H5P_DEFAULT), H5Oclose);
        if (auto v = g.ok() ? attr_number(g.get(), "format_version") : std::nullopt;
            v && *v > kHdf5FormatVersion)
            throw InputError(path, "written by a newer Gyroprint (format_version " +
                                       std::to_string(static_cast<long long>(*v)) +
                                       "); this version reads format_version " +
                                       std::to_string(kHdf5FormatVersion));
    }
    const std::string ds =
        opts.dataset.empty() ? default_dataset(file, path) : normalize_path(opts.dataset);
    const std::string w = ds_where(path, ds);
    DatasetInfo d = open_numeric(file, path, ds);
    const std::size_t n = static_cast<std::size_t>(d.dims[0]);
    const std::size_t C = d.rank == 2 ? static_cast<std::size_t>(d.dims[1]) : 1;

    Recording rec;
    rec.source = path;
    std::vector<std::vector<double>> cols;
    std::vector<std::size_t> col_index;
    if (d.rank == 2 && opts.hdf5_column) {
        if (*opts.hdf5_column < 0 || static_cast<std::size_t>(*opts.hdf5_column) >= C)
            throw InputError(w, "column " + std::to_string(*opts.hdf5_column) +
                                    " does not exist: the dataset has " + std::to_string(C) +
                                    " columns (numbered from 0)");
        cols.push_back(read_column(d, w, static_cast<hsize_t>(*opts.hdf5_column)));
        col_index.push_back(static_cast<std::size_t>(*opts.hdf5_column));
    } else if (d.rank == 1 || C == 1) {
        if (d.rank == 1 && opts.hdf5_column && *opts.hdf5_column != 0)
            throw InputError(w, "is 1-D; a column index applies only to 2-D datasets");
        cols.emplace_back();
        cols.back().reserve(n);
        advise_huge_pages(cols.back().data(), n * sizeof(double));
        cols.back().resize(n);
        read_all(d, w, cols.back().data());
        col_index.push_back(0);
    } else {
        cols.assign(C, std::vector<double>(n));
        read_columns(d, w, cols);
        for (std::size_t k = 0; k < C; ++k) col_index.push_back(k);
    }
    {
        Handle packed(H5Oopen(file, ds.c_str(), H5P_DEFAULT), H5Oclose);
        if (packed.ok()) apply_cf_packing(packed.get(), cols, w);
    }
    for (std::size_t k = 0; k < cols.size(); ++k)
        check_finite(cols[k], w, d.rank == 2 ? ", column " + std::to_string(col_index[k]) : "");
    if (n < 2) throw InputError(w, "expected at least 2 samples, found " + std::to_string(n));

    // Sample rate: attribute, else a sibling time dataset, else the option.
    step("reading the attributes of dataset " + ds);
    const char* rate_attr = nullptr;
    std::optional<double> rate = attr_up(file, ds, [&rate_attr](hid_t o) -> std::optional<double> {
        for (const char* a : {"sample_rate_hz", "sample_rate", "rate_hz", "rate", "fs"})
            if (auto v = attr_number(o, a)) {
                rate_attr = a;
                return v;
            }
        return std::nullopt;
    });
    if (rate && !(*rate > 0 && std::isfinite(*rate)))
        throw InputError(
            w, std::string("the sample rate attribute must be a positive number of Hz (") +
                   rate_attr + ")");
    // The range the text reader accepts from a time column: a rate of 1e12 or 1e-9 Hz is a
    // unit or encoding mistake and would give all-zero or infinite averaging times.
    if (rate && (*rate < kMinPlausibleRateHz || *rate > kMaxPlausibleRateHz)) {
        char v[32];
        std::snprintf(v, sizeof v, "%g", *rate);
        throw InputError(
            w, std::string("the sample rate attribute ") + rate_attr + " = " + v +
                   " Hz is implausible for a gyro recording (expected 0.001 Hz to 1e+07 Hz)");
    }
    if (!rate) {
        const std::string parent = parent_of(ds);
        for (const char* tn : {"time", "t", "timestamp", "timestamps"}) {
            std::string tp = (parent == "/" ? "" : parent) + "/" + tn;
            step("looking up dataset " + tp);
            if (tp == ds || !link_exists(file, tp)) continue;
            DatasetInfo td = open_numeric(file, path, tp);
            const std::string tw = ds_where(path, tp);
            if (td.rank != 1 || td.dims[0] != d.dims[0])
                throw InputError(tw, "expected a 1-D time dataset with " + std::to_string(n) +
                                         " values like " + ds);
            std::vector<double> t(n);
            read_all(td, tw, t.data());
            Handle to(H5Oopen(file, tp.c_str(), H5P_DEFAULT), H5Oclose);
            {
                std::vector<std::vector<double>> one{std::move(t)};
                if (to.ok()) apply_cf_packing(to.get(), one, tw);
                t = std::move(one.front());
            }
            check_finite(t, tw, "");
            TimeUnit tu = TimeUnit::Seconds;
            std::optional<std::string> us = attr_string(to.get(), "units");
            if (!us) us = attr_string(to.get(), "unit");
            if (opts.time_unit)
                tu = *opts.time_unit;
            else if (us) {
                auto pu = parse_time_unit(*us);
                if (!pu)
                    throw InputError(tw, "unknown time unit \"" + printable_text(*us) +
                                             "\"; expected s, ms, us or ns");
                tu = *pu;
            }
            const double t0 = t.front(), fct = to_seconds(tu);
            for (double& x : t) x = (x - t0) * fct;
            std::vector<std::vector<double>*> chp;
            for (auto& c : cols) chp.push_back(&c);
            TimestampCheckOptions tco;
            tco.gaps = opts.gaps;
            rec.timing = check_timestamps(
                t, chp, tco, [&](std::size_t i) { return tw + ", sample " + std::to_string(i); });
            if (!opts.time_unit && !opts.rate_hz) {
                check_plausible_rate(rec.timing.median_dt_s, tu, tw, "");
                if (!us) check_unitless_time(rec.timing.median_dt_s, tw, "", "");
            }
            rate = 1.0 / rec.timing.median_dt_s;
            break;
        }
    }
    if (!rate) rate = opts.rate_hz;
    if (!rate)
        throw InputError(
            w,
            "no sample rate: expected an attribute sample_rate_hz (or rate, fs), a sibling time "
            "dataset, or a sample rate given with the read options");
    if (!(*rate > 0 && std::isfinite(*rate)))
        throw InputError(w, "the sample rate must be a positive number of Hz");
    rec.sample_rate_hz = *rate;

    // Units and names.
    step("reading the attributes of dataset " + ds);
    Handle dso(H5Oopen(file, ds.c_str(), H5P_DEFAULT), H5Oclose);
    std::optional<std::vector<std::string>> channel_units =
        attr_strings(dso.get(), "channel_units");
    std::optional<std::string> units = attr_up(file, ds, [](hid_t o) -> std::optional<std::string> {
        if (auto v = attr_string(o, "units")) return v;
        return attr_string(o, "unit");
    });
    std::optional<std::vector<std::string>> names = attr_strings(dso.get(), "channel_names");
    if (names && names->size() == 1 && C > 1) {
        // "x,y,z" in one string
        std::vector<std::string> split;
        std::string cur;
        for (char ch : names->front()) {
            if (ch == ',') {
                split.push_back(cur);
                cur.clear();
            } else if (ch != ' ') {
                cur += ch;
            }
        }
        split.push_back(cur);
        names = split;
    }
    for (std::size_t k = 0; k < cols.size(); ++k) {
        Channel ch;
        const std::size_t ci = col_index[k];
        if (names && names->size() == C)
            ch.name = (*names)[ci];
        else
            ch.name = d.rank == 2 ? base_of(ds) + "[" + std::to_string(ci) + "]" : base_of(ds);
        if (opts.unit) {
            ch.unit = *opts.unit;
        } else {
            std::optional<std::string> u = units;
            if (channel_units && channel_units->size() == C) u = (*channel_units)[ci];
            if (u) {
                auto pu = parse_rate_unit(*u);
                if (!pu)
                    throw InputError(w, "unknown rate unit \"" + printable_text(*u) +
                                            "\"; expected deg/s, rad/s or deg/h");
                ch.unit = *pu;
            }
        }
        ch.samples = std::move(cols[k]);
        rec.channels.push_back(std::move(ch));
    }
    if (!opts.label.empty())
        rec.label = opts.label;
    else if (auto l = attr_up(file, ds, [](hid_t o) { return attr_string(o, "label"); });
             l && !l->empty())
        rec.label = *l;
    else
        rec.label = std::filesystem::path(path).stem().string();
    return rec;
}

}   // namespace gp
