#pragma once
// Gyroprint's results file (HDF5, kind = results): everything needed to reopen an EMDAV
// analysis as a session without recomputing — provenance, settings, the AV matrix with its
// confidence bounds, per-level coefficients with uncertainties, IMFs. Layout: docs/emdav.md.
#include <string>

#include "gyroprint/emdav/emdav.hpp"

namespace gp {

struct ResultsProvenance {
    std::string source;          // recording file
    std::string label;           // sensor label
    std::string channel;         // analysed channel
    std::string settings_json;   // the analysis settings
};

struct SavedResults {
    EmdavResult result;
    ResultsProvenance provenance;
};

// Atomic write (temporary file + rename).
void write_emdav_results(const std::string& path, const EmdavResult& r, const ResultsProvenance& p);
// Throws InputError naming the file and dataset when something is missing or malformed.
SavedResults read_emdav_results(const std::string& path);

} // namespace gp
