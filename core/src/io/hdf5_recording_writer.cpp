// A recording as a Gyroprint HDF5 file (/recording/rate, docs/hdf5-layout.md).
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/recording_reader.hpp"

namespace gp {

void write_hdf5_recording(const std::string& path, const Recording& rec) {
    if (rec.channels.empty()) throw InputError(path, "cannot write a recording without channels");
    const std::size_t n = rec.channels.front().samples.size();
    for (const auto& c : rec.channels)
        if (c.samples.size() != n)
            throw InputError(path, "cannot write a recording whose channels differ in length");
    if (!(rec.sample_rate_hz > 0))
        throw InputError(path, "cannot write a recording without a positive sample rate");
    const std::size_t C = rec.channels.size();
    std::vector<double> buf;
    if (C > 1) {
        buf.resize(n * C);
        for (std::size_t k = 0; k < C; ++k) {
            const auto& s = rec.channels[k].samples;
            for (std::size_t i = 0; i < n; ++i) buf[i * C + k] = s[i];
        }
    }
    const double* rows = C > 1 ? buf.data() : rec.channels.front().samples.data();
    std::vector<std::string> names, units;
    for (const auto& c : rec.channels) {
        names.push_back(c.name);
        units.emplace_back(unit_name(c.unit));
    }
    write_hdf5_file(path, "recording", [&](Hdf5Builder& b) {
        b.matrix("/recording/rate", rows, n, C);
        b.attribute("/recording/rate", "sample_rate_hz", rec.sample_rate_hz);
        b.attribute("/recording/rate", "units", units.front());
        b.attribute("/recording/rate", "channel_units", units);
        b.attribute("/recording/rate", "channel_names", names);
        b.attribute("/recording/rate", "label", rec.label);
        b.attribute("/recording/rate", "source", rec.source);
    });
}

}   // namespace gp
