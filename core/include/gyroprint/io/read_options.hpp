#pragma once
// How to read a recording file: which columns, which units, what to do with gaps.
#include <optional>
#include <string>
#include <vector>

#include "gyroprint/io/import_profile.hpp"
#include "gyroprint/recording/gap_policy.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp {

struct ReadOptions {
    // Gyro columns to read, by header name or 1-based index ("2", "w_RS_S_x").
    // Empty: every numeric column that is not the time column.
    std::vector<std::string> columns;
    std::optional<std::string> time_column;   // override auto-detection ("none" = no time column)
    std::optional<TimeUnit> time_unit;        // override the header's / default seconds
    std::optional<RateUnit> unit;             // override the header's / default deg/s
    std::optional<double> rate_hz;   // used when there is no time column; overrides nothing else
    std::string dataset;   // HDF5 dataset path ("" = Gyroprint layout or the only 1-D dataset)
    std::optional<int> hdf5_column;   // 0-based column of a 2-D dataset
    GapPolicy gaps = GapPolicy::Error;
    std::string label;   // sensor label ("" = file stem, or the profile's, e.g. Xsens DeviceId)
    // Import profile of text files (import_profile.hpp): Auto detects it from the header;
    // the explicit options above (columns, time_column, time_unit, unit, rate_hz) still win.
    // The profile used is reported in Recording::detected_profile.
    ImportProfile profile = ImportProfile::Auto;
    // Read the accelerometer columns (by name or unit, sensor_columns.hpp) instead of the gyro
    // ones, or the `columns` chosen; text files only. Samples are converted to m/s^2 from
    // accel_unit when given, else from the header's unit; without either it is an error.
    bool accelerometers = false;
    std::optional<AccelUnit> accel_unit;
};

}   // namespace gp
