#include "text_format.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fast_float/fast_float.h>

#include "common/printable_text.hpp"

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/input_source.hpp"

namespace gp::textio {

namespace {
constexpr std::size_t kPopulateLimit = std::size_t(256) << 20;
}

MappedFile::MappedFile(InMemory, std::string bytes) : buffer_(std::move(bytes)) {
    data_ = buffer_.data();
    size_ = buffer_.size();
}

MappedFile::MappedFile(const std::string& path, bool whole) {
    check_input_file_type(path);
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(path, std::string("cannot open file: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        int err = errno;
        ::close(fd);
        throw InputError(path, std::string("cannot read file: ") + std::strerror(err));
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(fd);
        throw InputError(path, "is a directory, expected a recording file");
    }
    if (S_ISREG(st.st_mode) && st.st_size > 0) {
        // Populated up front when it is read whole, except for big files: those are read
        // sequentially and released behind the parser (release_before), so that the file's
        // pages do not add the file size to the peak memory.
        const bool populate = whole && static_cast<std::size_t>(st.st_size) < kPopulateLimit;
        void* m = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                         MAP_PRIVATE | (populate ? MAP_POPULATE : 0), fd, 0);
        auto guard = m != MAP_FAILED
                         ? std::make_unique<MappingGuard>(m, static_cast<std::size_t>(st.st_size))
                         : nullptr;
        if (guard && guard->active()) {
            ::madvise(m, static_cast<std::size_t>(st.st_size), MADV_SEQUENTIAL | MADV_WILLNEED);
            map_ = m;
            data_ = static_cast<const char*>(m);
            size_ = static_cast<std::size_t>(st.st_size);
            guard_ = std::move(guard);
            ::close(fd);
            return;
        }
        if (m != MAP_FAILED) ::munmap(m, static_cast<std::size_t>(st.st_size));
    }
    // mmap failure or no free guard: one read loop into a buffer.
    char chunk[1 << 16];
    for (;;) {
        ssize_t r = ::read(fd, chunk, sizeof chunk);
        if (r < 0) {
            if (errno == EINTR) continue;
            int err = errno;
            ::close(fd);
            throw InputError(path, std::string("cannot read file: ") + std::strerror(err));
        }
        if (r == 0) break;
        buffer_.append(chunk, static_cast<std::size_t>(r));
    }
    ::close(fd);
    data_ = buffer_.data();
    size_ = buffer_.size();
}

void MappedFile::release_before(const char* upto) {
    if (!map_ || size_ < kPopulateLimit || upto <= data_) return;
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto begin = reinterpret_cast<std::uintptr_t>(map_);
    const auto end = std::min(reinterpret_cast<std::uintptr_t>(upto), begin + size_) / page * page;
    if (end > begin) ::madvise(map_, end - begin, MADV_DONTNEED);
}

MappedFile::~MappedFile() {
    guard_.reset();   // before the range can be reused by another mapping
    if (map_) ::munmap(map_, size_);
}

std::string_view trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && (is_blank(s[b]) || s[b] == '\r')) ++b;
    while (e > b && (is_blank(s[e - 1]) || s[e - 1] == '\r')) --e;
    return s.substr(b, e - b);
}

bool blank_line(std::string_view s) {
    for (char c : s)
        if (!is_blank(c) && c != '\r') return false;
    return true;
}

bool comment_line(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size() && is_blank(s[i])) ++i;
    if (i < s.size() && s[i] == '#') return true;
    return i + 1 < s.size() && s[i] == '/' && s[i + 1] == '/';
}

static std::string_view unquote(std::string_view c) {
    if (c.size() >= 2 && c.front() == '"' && c.back() == '"')
        return trim(c.substr(1, c.size() - 2));
    return c;
}

void split_cells(std::string_view line, char delim, std::vector<std::string_view>& out) {
    out.clear();
    if (delim == kWhitespace) {
        std::size_t i = 0;
        const std::size_t n = line.size();
        while (true) {
            while (i < n && (is_blank(line[i]) || line[i] == '\r')) ++i;
            if (i >= n) break;
            std::size_t b = i;
            while (i < n && !is_blank(line[i]) && line[i] != '\r') ++i;
            out.push_back(unquote(line.substr(b, i - b)));
        }
        return;
    }
    std::size_t b = 0;
    while (true) {
        std::size_t e = line.find(delim, b);
        if (e == std::string_view::npos) {
            out.push_back(unquote(trim(line.substr(b))));
            break;
        }
        out.push_back(unquote(trim(line.substr(b, e - b))));
        b = e + 1;
    }
}

char detect_delimiter(std::string_view line) {
    if (line.find(';') != std::string_view::npos) return ';';
    if (line.find(',') != std::string_view::npos) return ',';
    if (line.find('\t') != std::string_view::npos) {
        // Tabs mixed with runs of spaces are treated as free whitespace.
        std::string_view t = trim(line);
        if (t.find("  ") == std::string_view::npos) return '\t';
    }
    return kWhitespace;
}

NumberStatus parse_number(std::string_view cell, double& value, char decimal_point) {
    if (cell.empty()) return NumberStatus::Empty;
    const char* first = cell.data();
    const char* last = first + cell.size();
    if (*first == '+') {
        ++first;
        if (first == last || *first == '-' || *first == '+') return NumberStatus::NotNumber;
    }
    auto r = fast_float::from_chars_advanced(
        first, last, value,
        fast_float::parse_options{fast_float::chars_format::general, decimal_point});
    if (r.ec == std::errc::result_out_of_range) return NumberStatus::OutOfRange;
    if (r.ec != std::errc() || r.ptr != last) return NumberStatus::NotNumber;
    if (!std::isfinite(value)) {
        const char* p = first;
        if (*p == '-') ++p;
        if (p < last && (*p == 'n' || *p == 'N' || *p == 'i' || *p == 'I'))
            return NumberStatus::NonFinite;
        return NumberStatus::OutOfRange;
    }
    return NumberStatus::Ok;
}

std::string lower(std::string_view s) {
    std::string r(s);
    for (char& c : r)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return r;
}

HeaderName analyze_header(std::string_view cell) {
    HeaderName h;
    std::string_view c = trim(cell);
    while (!c.empty() && c.front() == '#') c = trim(c.substr(1));
    h.full = std::string(c);
    std::size_t open = c.find_first_of("[(");
    // "gyro_rad[0]" (PX4 ulog2csv): a bracketed array index is part of the name, not a unit.
    if (open != std::string_view::npos && c[open] == '[' && c.back() == ']' &&
        open + 2 < c.size()) {
        std::string_view inside = c.substr(open + 1, c.size() - open - 2);
        if (inside.find_first_not_of("0123456789") == std::string_view::npos)
            open = std::string_view::npos;
    }
    if (open != std::string_view::npos && open > 0) {
        char close = c[open] == '[' ? ']' : ')';
        std::size_t end = c.find(close, open + 1);
        if (end == std::string_view::npos) end = c.size();
        h.name = std::string(trim(c.substr(0, open)));
        h.unit = std::string(trim(c.substr(open + 1, end - open - 1)));
    } else {
        h.name = h.full;
    }
    h.stem = h.name;
    std::size_t us = h.name.rfind('_');
    if (us != std::string::npos && us > 0 && us + 1 < h.name.size()) {
        h.suffix_unit = h.name.substr(us + 1);
        h.stem = h.name.substr(0, us);
    }
    return h;
}

bool is_time_name(const HeaderName& h) {
    std::string n = lower(h.name);
    return n == "t" || n.rfind("time", 0) == 0;
}

namespace {
bool valid_utf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const std::size_t len = c < 0x80           ? 1
                                : (c >> 5) == 0x6  ? 2
                                : (c >> 4) == 0xE  ? 3
                                : (c >> 3) == 0x1E ? 4
                                                   : 0;
        if (len == 0 || (len == 2 && c < 0xC2) || i + len > s.size()) return false;
        for (std::size_t k = 1; k < len; ++k)
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
        i += len;
    }
    return true;
}
}   // namespace

std::string utf8_or_latin1(std::string_view s) {
    if (valid_utf8(s)) return std::string(s);
    std::string r;
    for (unsigned char c : s) {
        if (c < 0x80) {
            r += static_cast<char>(c);
        } else {
            r += static_cast<char>(0xC0 | (c >> 6));
            r += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    return r;
}

std::string quote(std::string_view s) {
    std::string r(1, '"');
    r += printable_text(s, 40);
    r += '"';
    return r;
}

}   // namespace gp::textio
