#pragma once
// Saving and reopening an analysis as a session: Gyroprint's results HDF5 file
// (*.gyroprint.h5, kind = results; layout in docs/emdav.md) through the core's
// write_emdav_results / read_emdav_results. Reopening never recomputes.
#include <QString>
#include <memory>

#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/recording/recording.hpp"
#include "session/analysis_settings.hpp"
#include "session/dataset.hpp"

namespace gp::ui {

// True for an HDF5 file whose /gyroprint@kind is "results". Never throws.
bool isResultsFile(const QString& path);

// The analysis settings as the JSON object stored in the file's settings attribute
// ({"estimator": "oadev", "tau_grid": "octave", ..., "description": "..."}).
QString settingsToJson(const AnalysisSettings& s);
// Parses settingsToJson's output; false (and `s` untouched) for anything else, e.g. the
// CLI's plain description text.
bool settingsFromJson(const QString& json, AnalysisSettings& s);

// Writes the shown result of `d` (atomically, by the core's writer). "" or the reason.
QString saveSession(const Dataset& d, const QString& path);

struct LoadedSession {
    Recording recording;            // one channel: the original rebuilt as sum(IMFs) + residue
    std::shared_ptr<const EmdavResult> result;
    AnalysisSettings settings;      // parsed from the file, defaults if it holds no JSON
    QString settingsText;           // the stored settings text as is
    QString source;                 // the recording the analysis was made from
};
// Throws gp::InputError (naming the file) on anything unreadable. Safe on a worker thread.
LoadedSession loadSession(const QString& path);

} // namespace gp::ui
