// gyroprint-cli emd: the decomposition itself, as CSV (imf1..imfK,residue) or HDF5.
#include <algorithm>
#include <cctype>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/results_writer.hpp"

namespace gp::cli {

namespace {
// Without case: cameras, Windows tools and FAT volumes write "RUN1.CSV".
bool ends_with(const std::string& s, const std::string& suffix) {
    if (s.size() < suffix.size()) return false;
    return std::equal(suffix.begin(), suffix.end(), s.end() - std::ptrdiff_t(suffix.size()),
                      [](char a, char b) {
                          return std::tolower(static_cast<unsigned char>(a)) ==
                                 std::tolower(static_cast<unsigned char>(b));
                      });
}
}   // namespace

Runner add_emd_command(CLI::App& app) {
    struct Opts {
        InputOptions in;
        EmdOptions emd;
        std::string output;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand(
        "emd",
        "Empirical mode decomposition (natural cubic spline envelopes, mirrored-extrema ends). "
        "CSV output: columns imf1..imfK,residue, one row per sample, full double precision; "
        ".h5 output: Gyroprint's HDF5 layout (/emd/imfs, /emd/residue)");
    add_input_options(*cmd, o->in, true, false);
    add_emd_options(*cmd, o->emd);
    cmd->add_option("--output,-o", o->output, "Output file, .csv or .h5")->required();

    return [o]() {
        const bool h5 = ends_with(o->output, ".h5") || ends_with(o->output, ".hdf5");
        if (!h5 && !ends_with(o->output, ".csv"))
            throw UsageError("--output: expected a file name ending in .csv or .h5, got '" +
                             o->output + "'");
        check_outputs(o->in, {{o->output, "--output"}});
        EmdSettings s = make_emd_settings(o->emd);
        auto ch = load_channel(o->in);
        const auto& x = ch.samples();
        const EmdMethod method = make_emd_method(o->emd);
        const std::string units(unit_name(ch.unit()));
        // EMD to HDF5: each IMF goes to the file from the sift buffer as it is finished (none
        // kept, no staging copy); the ensembles and CSV need the whole decomposition first.
        const bool streamed = h5 && method == EmdMethod::Emd && !x.empty();
        Decomposition d;
        if (streamed) {
            d = write_hdf5_decomposition(
                o->output, x.size(), ch.recording.sample_rate_hz, units,
                [&](const ImfSink& sink) { return emd(x, s, nullptr, sink, false); });
        } else {
            switch (method) {
                case EmdMethod::Emd:
                    d = emd(x, s);
                    break;
                case EmdMethod::Eemd:
                    d = eemd(x, s, make_ensemble_settings(o->emd));
                    break;
                case EmdMethod::Ceemdan:
                    d = ceemdan(x, s, make_ensemble_settings(o->emd));
                    break;
            }
        }
        for (std::size_t k = 0; k < d.info.size(); ++k)
            if (d.info[k].hit_sift_cap && s.rule != StopRule::FixedSifts)
                std::cerr << "note: IMF " << k + 1 << " reached the sift cap (" << s.max_sifts
                          << ") before its stop rule was met\n";
        // A monotonic or constant signal has no oscillation to extract: say so rather than
        // leave the user wondering why the output is one column.
        if (d.info.empty())
            std::cerr << "note: the signal has too few extrema for an IMF (constant or monotonic); "
                         "the output holds only the residue, equal to the input\n";
        if (d.hit_imf_cap)
            std::cerr << "note: stopped at the IMF cap; the residue is not monotonic\n";
        if (streamed) return 0;
        if (h5)
            write_hdf5_decomposition(o->output, d.imfs, d.residue, ch.recording.sample_rate_hz,
                                     units, d.settings_description);
        else
            write_imfs_csv(o->output, d);
        return 0;
    };
}

}   // namespace gp::cli
