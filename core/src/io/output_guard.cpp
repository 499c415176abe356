#include "gyroprint/io/output_guard.hpp"

#include <filesystem>
#include <sys/stat.h>

#include "gyroprint/io/atomic_write.hpp"

namespace gp {
namespace {

namespace fs = std::filesystem;

struct Identity {
    std::string canonical;   // "" when it cannot be resolved
    dev_t dev = 0;
    ino_t ino = 0;
    bool exists = false;
};

// The canonical path of a file that may not exist yet: its folder resolved, then its name.
std::string canonical_of(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::absolute(path, ec);
    if (ec) return {};
    auto c = fs::weakly_canonical(p, ec);
    return ec ? std::string() : c.string();
}

Identity identify(const std::string& path) {
    Identity id;
    id.canonical = canonical_of(path);
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        id.exists = true;
        id.dev = st.st_dev;
        id.ino = st.st_ino;
    }
    return id;
}

bool same(const Identity& a, const Identity& b) {
    if (a.exists && b.exists) return a.dev == b.dev && a.ino == b.ino;
    return !a.canonical.empty() && a.canonical == b.canonical;
}

bool is_process_stream(const std::string& p) {
    return p.empty() || p == "-" || p.rfind("/dev/std", 0) == 0 || p.rfind("/dev/fd/", 0) == 0 ||
           p.rfind("/proc/self/fd/", 0) == 0;
}

// Each input with the files a reader takes from it.
std::vector<std::pair<std::string, Identity>> input_files(const std::vector<std::string>& inputs) {
    std::vector<std::pair<std::string, Identity>> out;
    for (const auto& in : inputs) {
        if (is_process_stream(in)) continue;
        out.emplace_back(in, identify(in));
        std::error_code ec;
        fs::path folder;
        if (fs::is_directory(in, ec))
            folder = in;
        else if (fs::path(in).filename() == "metadata.yaml")
            folder = fs::path(in).parent_path();
        if (folder.empty()) continue;
        for (const auto& e : fs::directory_iterator(folder.empty() ? "." : folder, ec))
            if (e.is_regular_file(ec))
                out.emplace_back(e.path().string(), identify(e.path().string()));
    }
    return out;
}

}   // namespace

void check_outputs_are_not_inputs(const std::vector<NamedOutput>& outputs,
                                  const std::vector<std::string>& inputs) {
    const auto files = input_files(inputs);
    for (const auto& o : outputs) {
        if (is_process_stream(o.path)) continue;
        // A link is followed as the writer follows it: its target is what would be replaced.
        const Identity out = identify(resolve_output_links(o.path));
        for (const auto& [name, id] : files)
            if (same(out, id))
                throw OutputIsInputError(
                    o.option + " " + o.path + " is the input " + name +
                    "; writing it would destroy the recording: choose another output");
    }
}

}   // namespace gp
