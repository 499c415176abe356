// The first rows of a text recording as cells, for the import dialog (preview_text).
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/input_source.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "import_profile_rules.hpp"
#include "text_format.hpp"
#include "text_layout.hpp"

namespace gp {
namespace {
using namespace textio;

TextPreview preview_from(MappedFile& file, const std::string& path, int max_rows);

}   // namespace

TextPreview preview_text(const std::string& path, int max_rows) {
    // A bounded prefix, cut at a line end: a preview of a 2 GiB file (or of one 2 GiB line)
    // costs what its first rows cost.
    constexpr std::size_t kPreviewMiB = 16;   // a 10 MB header name still previews
    constexpr std::size_t kPreviewBytes = kPreviewMiB << 20;
    check_input_file_type(path);
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError(path, std::string("cannot open file: ") + std::strerror(errno));
    std::string head(kPreviewBytes + 1, '\0');
    const std::size_t got = std::fread(head.data(), 1, head.size(), f);
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) throw InputError(path, "cannot read file");
    head.resize(got);
    refuse_compressed_file(path, head);
    if (got > kPreviewBytes) {
        const std::size_t nl = head.rfind('\n', kPreviewBytes - 1);
        if (nl == std::string::npos)
            throw InputError(at(path, 1), "the first line is longer than " +
                                              std::to_string(kPreviewMiB) +
                                              " MiB: expected a header or a row of numbers");
        head.resize(nl + 1);
    }
    MappedFile file(MappedFile::InMemory{}, std::move(head));
    return preview_from(file, path, max_rows);
}

namespace {

TextPreview preview_from(MappedFile& file, const std::string& path, int max_rows) {
    Layout L = analyze(file, path);
    TextPreview pv;
    pv.header = L.header;
    pv.delimiter = L.delim == kWhitespace ? ' ' : L.delim;
    for (std::size_t c = 0; c < L.header.size(); ++c)
        if (is_time_name(analyze_header(L.header[c]))) {
            pv.time_column = static_cast<int>(c);
            break;
        }
    if (ImportProfile p = detect_profile(L.header, L.preamble); p != ImportProfile::Generic) {
        try {
            pv.time_column = plan_profile(p, L.header, L.preamble, path, std::nullopt).time;
        } catch (const InputError&) {
            // the reader will report it; the preview keeps the generic guess
        }
    }
    LineReader r{L.first_data, L.end, L.first_data_line - 1, L.eol};
    std::string_view line;
    std::vector<std::string_view> cells;
    while (static_cast<int>(pv.rows.size()) < max_rows && r.next(line)) {
        if (blank_line(line) || comment_line(line)) continue;
        split_cells(line, L.delim, cells);
        pv.rows.emplace_back(cells.begin(), cells.end());
    }
    return pv;
}

}   // namespace

}   // namespace gp
