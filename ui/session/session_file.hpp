#pragma once
// Saving and reopening an analysis as a session: Gyroprint's results HDF5 file
// (*.gyroprint.h5, kind = results; layout in docs/emdav.md) through the core's
// write_emdav_results / read_emdav_results. Reopening never recomputes.
#include "gyroprint/common/progress.hpp"
#include <QString>
#include <memory>

#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/recording/recording.hpp"
#include "session/analysis_settings.hpp"
#include "session/dataset.hpp"

namespace gp::ui {

// True for an HDF5 file whose /gyroprint@kind is "results", false for any other or unreadable
// file. Throws only Cancelled (`progress`) and HangError (libhdf5 stopped answering on it).
bool isResultsFile(const QString& path, const Progress* progress = nullptr);

// The analysis settings as the JSON stored in the file's settings attribute: the core's schema
// "gyroprint-analysis-settings" (results_settings_json, docs/hdf5-layout.md), the same that
// `gyroprint-cli emdav --results` writes.
QString settingsToJson(const AnalysisSettings& s);
// Parses that schema, or the GUI-only "gyroprint-gui-settings/1" JSON of earlier files; false
// (and `s` untouched) for anything else, e.g. the plain description older CLI files hold.
// `s.display` (a view preference, not stored) is kept.
bool settingsFromJson(const QString& json, AnalysisSettings& s);

// Writes the result of one axis of `d` (atomically, by the core's writer): `axis` < 0 = the
// axis shown. "" or the reason ("cancelled" once `cancel` is set: the target is untouched).
QString saveSession(const Dataset& d, const QString& path, int axis = -1,
                    const CancelToken* cancel = nullptr);
// The results file of one axis next to `path`: NAME.gyroprint.h5 -> NAME_AXIS.gyroprint.h5.
QString axisSessionPath(const QString& path, const QString& axisName);

struct LoadedSession {
    Recording recording;   // one channel: the original rebuilt as sum(IMFs) + residue
    std::shared_ptr<const EmdavResult> result;
    AnalysisSettings settings;   // parsed from the file, defaults if it holds no JSON
    QString settingsText;        // the stored settings text as is
    // Non-empty when the settings could not be read (plain text of an older file, or malformed):
    // `settings` are then the defaults, and this says so and why. The results themselves load.
    QString settingsWarning;
    QString source;   // the recording the analysis was made from
};
// Throws gp::InputError (naming the file) on anything unreadable, gp::Cancelled when the
// progress's token is cancelled (the HDF5 helper is killed). Safe on a worker thread.
LoadedSession loadSession(const QString& path, const Progress* progress = nullptr);

}   // namespace gp::ui
