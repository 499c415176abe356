#pragma once
// Gyroprint's results file (HDF5, kind = results): everything needed to reopen an EMDAV
// analysis as a session without recomputing — provenance, settings, the AV matrix with its
// confidence bounds, per-level coefficients with uncertainties, IMFs. Layout: docs/hdf5-layout.md.
#include <optional>
#include <string>

#include "gyroprint/common/progress.hpp"
#include "gyroprint/emdav/emdav.hpp"

namespace gp {

// The analysis settings of a results file (/results@settings), one JSON schema for every writer
// (gyroprint-cli emdav --results and the GUI): "gyroprint-analysis-settings", version 1,
// documented field by field in docs/hdf5-layout.md.
inline constexpr const char* kResultsSettingsSchema = "gyroprint-analysis-settings";
inline constexpr int kResultsSettingsVersion = 1;

struct ResultsSettings {
    EmdavSettings analysis;    // everything that determines the result
    std::string description;   // the same in words, for people
    std::string written_by;    // e.g. "gyroprint-cli 0.1.0"
};

// The JSON text of `s` (schema above). The tau grid is written in parse_tau_grid's syntax
// ("octave", "decade", "all", "per-decade:N", "1,2,4").
std::string results_settings_json(const ResultsSettings& s);
// nullopt when `text` is not a JSON object of this schema (e.g. the plain-text description that
// Gyroprint <= 0.1.0's CLI stored). Throws InputError(where, ...) naming the key when it is
// this schema but a value is missing, of the wrong type or out of range, or when its version is
// newer than kResultsSettingsVersion.
std::optional<ResultsSettings> parse_results_settings_json(const std::string& text,
                                                           const std::string& where);

struct ResultsProvenance {
    std::string source;          // recording file
    std::string label;           // sensor label
    std::string channel;         // analysed channel
    std::string settings_json;   // the analysis settings (results_settings_json), stored as is
};

struct SavedResults {
    EmdavResult result;
    ResultsProvenance provenance;
    // provenance.settings_json parsed; nullopt when it is not of the schema (older files) or
    // malformed, in which case settings_problem says what is wrong with it (never throws).
    std::optional<ResultsSettings> settings;
    std::string settings_problem;
};

// Atomic write (temporary file + rename). A cancelled `progress` throws Cancelled at the next
// check (before the IMFs, before the rename) and leaves the target untouched.
void write_emdav_results(const std::string& path, const EmdavResult& r, const ResultsProvenance& p,
                         const Progress* progress = nullptr);
// Throws InputError naming the file and dataset when something is missing or malformed.
// libhdf5 runs in the helper process gyroprint-hdf5-reader (a corrupt file that crashes or hangs
// libhdf5 is an InputError, after at most GYROPRINT_HDF5_TIMEOUT_S = 30 s of silence); a
// cancelled progress token kills the helper and throws Cancelled within ~50 ms.
SavedResults read_emdav_results(const std::string& path, const Progress* progress = nullptr);

}   // namespace gp
