#pragma once
// Private helpers of the text reader: mapped input, line/cell splitting, number parsing,
// header-name analysis. Not part of the public API.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyroprint/recording/units.hpp"
#include "mapping_guard.hpp"

namespace gp::textio {

// Read-only view of a whole file (mmap, or one big read when mmap is not possible), or of
// bytes already in memory (standard input).
class MappedFile {
public:
    // throws InputError(path, ...). `whole`: the whole file will be read, so the mapping is
    // populated up front (far fewer page faults than touching it page by page). Only regular
    // files are opened (check_input_file_type).
    explicit MappedFile(const std::string& path, bool whole = true);
    struct InMemory {};
    MappedFile(InMemory, std::string bytes);
    ~MappedFile();
    // The file shrank while mapped (mapping_guard.hpp): the bytes read are not its content.
    bool truncated() const { return guard_ && guard_->truncated(); }
    std::size_t mapped_size() const { return map_ ? size_ : 0; }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    const char* data() const { return data_; }
    std::size_t size() const { return size_; }
    // The caller is done with [data(), upto): a large mapping gives those pages back (RSS stays
    // bounded while a 2 GB file is parsed; they would be read again from the file if touched).
    void release_before(const char* upto);

private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    void* map_ = nullptr;
    std::string buffer_;
    std::unique_ptr<MappingGuard> guard_;
};

// Delimiter kinds: ',', ';', '\t' split at that character; ' ' splits at runs of blanks.
constexpr char kWhitespace = ' ';

inline bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s);
bool blank_line(std::string_view s);
bool comment_line(std::string_view s);   // starts with '#' or '//' (after leading blanks)

// Split a line into trimmed cells (quotes around a cell are removed).
void split_cells(std::string_view line, char delim, std::vector<std::string_view>& out);
// Delimiter of a data line: ';' if present, else ',', else '\t', else whitespace.
char detect_delimiter(std::string_view line);

enum class NumberStatus { Ok, Empty, NotNumber, NonFinite, OutOfRange };
NumberStatus parse_number(std::string_view cell, double& value, char decimal_point = '.');

// A header cell split into its name and unit: "w_RS_S_x [rad s^-1]" -> {"w_RS_S_x", "rad s^-1"},
// "gyro_x (deg/s)" -> {"gyro_x", "deg/s"}; a "_suffix" (rate_dph, time_us) is reported as
// suffix_unit, to be used only if it parses as the expected kind of unit.
struct HeaderName {
    std::string full;          // trimmed cell, '#' prefix removed
    std::string name;          // without bracketed unit
    std::string unit;          // text inside [...] or (...), "" if none
    std::string stem;          // name without the _suffix
    std::string suffix_unit;   // text after the last '_' or "" if none
};
HeaderName analyze_header(std::string_view cell);
bool is_time_name(const HeaderName& h);

// `s` itself when it is valid UTF-8, else `s` read as Latin-1 (ISO 8859-1) in UTF-8: a header
// written by a Windows tool ("gyro_x [\xB0/s]") keeps its degree sign.
std::string utf8_or_latin1(std::string_view s);

// Printable, shortened copy of user text for messages.
std::string quote(std::string_view s);
std::string lower(std::string_view s);

}   // namespace gp::textio
