#pragma once
// Reading recordings from text (CSV/TSV/whitespace) and HDF5 files.
#include <string>
#include <vector>

#include "gyroprint/common/progress.hpp"
#include "gyroprint/io/read_options.hpp"
#include "gyroprint/recording/recording.hpp"

namespace gp {

// Detects the format from the content (HDF5 signature) and reads it. Only a regular file is
// opened (a FIFO or a device is refused without blocking: check_input_file_type).
// Throws InputError naming the file and line/dataset on any problem.
Recording read_recording(const std::string& path, const ReadOptions& opts = {},
                         const Progress* progress = nullptr);

// A recording held in memory (standard input), probed and parsed in the one buffer; `name`
// names it in messages. Only text: HDF5 and bag content is refused (those readers need a
// file), so is an empty buffer.
Recording read_recording_bytes(std::string bytes, const std::string& name,
                               const ReadOptions& opts = {}, const Progress* progress = nullptr);
Recording read_text_recording_bytes(std::string bytes, const std::string& name,
                                    const ReadOptions& opts = {},
                                    const Progress* progress = nullptr);

Recording read_text_recording(const std::string& path, const ReadOptions& opts = {},
                              const Progress* progress = nullptr);
// HDF5 recordings are read by a short-lived helper process (gyroprint-hdf5-reader, installed
// next to the executables or in libexec/gyroprint; GYROPRINT_HDF5_HELPER overrides the path)
// that sends the samples back through a pipe: a corrupt file that crashes or hangs libhdf5
// becomes an InputError ("the HDF5 library crashed while reading dataset X; the file is
// corrupt"), never a crash of the caller. A helper silent for GYROPRINT_HDF5_TIMEOUT_S
// seconds (default 30) is killed. Progress is reported and cancellation (gp::Cancelled)
// takes effect within about 50 ms.
Recording read_hdf5_recording(const std::string& path, const ReadOptions& opts = {},
                              const Progress* progress = nullptr);

// Writes a recording in Gyroprint's HDF5 layout (docs/hdf5-layout.md), atomically.
void write_hdf5_recording(const std::string& path, const Recording& rec);

// Preview for the GUI import dialog: the first `max_rows` data rows split into cells,
// the detected header names and the detected delimiter.
struct TextPreview {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    char delimiter = ',';
    int time_column = -1;   // 0-based, -1 = none detected
};
TextPreview preview_text(const std::string& path, int max_rows = 20);

}   // namespace gp
