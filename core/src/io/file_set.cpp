#include "gyroprint/io/file_set.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <pthread.h>
#include <unistd.h>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/temp_files.hpp"
#include "temp_write.hpp"

namespace gp {
namespace {

namespace fs = std::filesystem;

// Holds back, in this thread, the signals that end a run from the terminal or a job controller
// while the set is switched, so that the renames are not cut in the middle; a pending one
// arrives after. Other threads (oneTBB's workers) may still take one: a handler that asks
// defer_signal() (gyroprint-cli's does) leaves it for the end of the CriticalSection.
class HeldSignals {
public:
    HeldSignals() {
        sigset_t set;
        sigemptyset(&set);
        for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&set, s);
        pthread_sigmask(SIG_BLOCK, &set, &old_);
    }
    ~HeldSignals() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

private:
    sigset_t old_;
};

void fsync_folder(const fs::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}   // namespace

void write_file_set(const std::string& folder, const std::vector<FileSetMember>& members,
                    const std::vector<std::string>& obsolete) {
    if (members.empty()) return;
    const fs::path dir(folder);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(folder, "cannot create the output folder: " + ec.message());
    sweep_stale_temporary_files(folder);

    struct Pending {
        std::string tmp, target;
        std::unique_ptr<TemporaryFile> registered;
    };
    std::vector<Pending> pending;
    const auto discard = [&] {
        for (const auto& p : pending) ::unlink(p.tmp.c_str());
    };
    try {
        for (const auto& m : members) {
            const std::string target = (dir / m.name).string();
            Pending p{temporary_path_for(target), target, nullptr};
            p.registered = std::make_unique<TemporaryFile>(p.tmp);
            pending.push_back(std::move(p));
            detail::write_new_file(pending.back().tmp, target, detail::existing_mode(target),
                                   m.write);
        }
    } catch (...) {
        discard();
        throw;
    }

    HeldSignals held;
    CriticalSection switching;
    const Pending& marker = pending.back();
    if (::unlink(marker.target.c_str()) != 0 && errno != ENOENT) {
        const int err = errno;
        discard();
        throw InputError(marker.target, std::string("cannot replace file: ") + std::strerror(err));
    }
    for (std::size_t i = 0; i < pending.size(); ++i) {
        if (i + 1 < pending.size() &&
            ::rename(pending[i].tmp.c_str(), pending[i].target.c_str()) == 0)
            continue;
        if (i + 1 == pending.size()) {
            for (const auto& name : obsolete) {
                const bool member =
                    std::any_of(members.begin(), members.end(),
                                [&](const FileSetMember& m) { return m.name == name; });
                if (!member) ::unlink((dir / name).c_str());
            }
            if (::rename(marker.tmp.c_str(), marker.target.c_str()) == 0) break;
        }
        const int err = errno;
        for (std::size_t j = i; j < pending.size(); ++j) ::unlink(pending[j].tmp.c_str());
        throw InputError(pending[i].target,
                         std::string("cannot replace file: ") + std::strerror(err));
    }
    fsync_folder(dir);
}

}   // namespace gp
