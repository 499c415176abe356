// The parent side of the HDF5 sandbox: read_hdf5_recording() runs gyroprint-hdf5-reader
// (posix_spawn: no fork of a multithreaded process, nothing but exec in the child) and reads
// its frames from a pipe. A helper that dies by a signal, exits without an answer or stays
// silent too long becomes an InputError naming the file and the step libhdf5 was at.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/huge_pages.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/input_source.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/recording_reader.hpp"
#include "io/hdf5_internal.hpp"

extern char** environ;

namespace gp {
namespace {

using namespace h5sandbox;

// Where the helper is: $GYROPRINT_HDF5_HELPER, next to the running executable, in
// ../libexec/gyroprint from it (the install layout), the configured install path, the
// build tree. The last two are set by cmake/hdf5_sandbox.cmake.
std::vector<std::string> helper_candidates() {
    std::vector<std::string> c;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto dir = exe.parent_path();
        c.push_back((dir / kHelperName).string());
        c.push_back((dir.parent_path() / "libexec" / "gyroprint" / kHelperName).string());
    }
#ifdef GYROPRINT_HDF5_HELPER_INSTALL_PATH
    c.emplace_back(GYROPRINT_HDF5_HELPER_INSTALL_PATH);
#endif
#ifdef GYROPRINT_HDF5_HELPER_BUILD_PATH
    c.emplace_back(GYROPRINT_HDF5_HELPER_BUILD_PATH);
#endif
    return c;
}

std::string find_helper(const std::string& path) {
    if (const char* e = std::getenv("GYROPRINT_HDF5_HELPER"); e && *e) return e;
    const auto c = helper_candidates();
    for (const auto& p : c)
        if (::access(p.c_str(), X_OK) == 0) return p;
    std::string list;
    for (const auto& p : c) list += (list.empty() ? "" : ", ") + p;
    throw InputError(path, std::string("cannot read HDF5 files: the helper program ") +
                               kHelperName + " is not installed (looked for " + list + ")");
}

double timeout_s() {
    if (const char* e = std::getenv("GYROPRINT_HDF5_TIMEOUT_S"); e && *e) {
        const double v = std::strtod(e, nullptr);
        if (v > 0) return v;
    }
    return 30.0;
}

std::string signal_name(int sig) {
    const char* abbrev = sigabbrev_np(sig);
    return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

// The running helper; killed and reaped on every way out.
class Child {
public:
    // samples_fd >= 0 is given to the helper as its descriptor 3.
    Child(const std::string& helper, const std::vector<std::string>& args, const std::string& path,
          int samples_fd)
        : path_(path) {
        int fds[2];
        if (::pipe2(fds, O_CLOEXEC) != 0)
            throw InputError(path,
                             std::string("cannot start the HDF5 reader: ") + std::strerror(errno));
        fd_ = fds[0];
        ::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);   // fewer round trips for big recordings
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
        posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
        if (samples_fd >= 0) posix_spawn_file_actions_adddup2(&fa, samples_fd, 3);
        if (!std::getenv("GYROPRINT_HDF5_DEBUG"))
            posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
        // Default signal dispositions and no blocked signals in the helper, whatever the
        // calling thread has (GUI worker threads, the CLI's SIGINT handling).
        posix_spawnattr_t at;
        posix_spawnattr_init(&at);
        sigset_t none, all;
        sigemptyset(&none);
        sigfillset(&all);
        sigdelset(&all, SIGKILL);
        sigdelset(&all, SIGSTOP);
        posix_spawnattr_setsigmask(&at, &none);
        posix_spawnattr_setsigdefault(&at, &all);
        posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>(helper.c_str()));
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        const int rc = ::posix_spawn(&pid_, helper.c_str(), &fa, &at, argv.data(), environ);
        posix_spawn_file_actions_destroy(&fa);
        posix_spawnattr_destroy(&at);
        ::close(fds[1]);
        if (rc != 0) {
            ::close(fd_);
            fd_ = -1;
            pid_ = -1;
            throw InputError(path,
                             "cannot start the HDF5 reader " + helper + ": " + std::strerror(rc));
        }
    }
    ~Child() {
        if (fd_ >= 0) ::close(fd_);
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            reap();
        }
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;

    // Reads exactly n bytes; false at end of file. Polls in 50 ms slices for cancellation
    // and gives up after `timeout` seconds without a byte in which the helper could run: time
    // it was stopped (Ctrl-Z, SIGSTOP) or this process was (a gap far beyond one poll slice:
    // stopped with it, or the machine asleep) is not a hang of libhdf5.
    bool read_exact(void* buf, std::size_t n, const Progress* progress, double timeout,
                    const std::string& step) {
        char* p = static_cast<char*>(buf);
        double waited = 0;
        auto last = std::chrono::steady_clock::now();
        while (n > 0) {
            check_cancel(progress);
            pollfd pf{fd_, POLLIN, 0};
            const int r = ::poll(&pf, 1, 50);
            if (r < 0 && errno != EINTR)
                throw InputError(path_, std::string("reading the HDF5 reader's answer: ") +
                                            std::strerror(errno));
            if (r <= 0) {
                const auto now = std::chrono::steady_clock::now();
                const double slice = std::chrono::duration<double>(now - last).count();
                last = now;
                if (slice < 1.0 && !stopped()) waited += slice;
                if (waited > timeout) {
                    char buf2[64];
                    std::snprintf(buf2, sizeof buf2, "%g", timeout);
                    throw HangError(path_,
                                    "the HDF5 library did not respond for " + std::string(buf2) +
                                        " s while " + step +
                                        "; the file is probably corrupt (stopped reading it)");
                }
                continue;
            }
            const ssize_t got = ::read(fd_, p, std::min<std::size_t>(n, std::size_t(1) << 30));
            if (got < 0) {
                if (errno == EINTR || errno == EAGAIN) continue;
                throw InputError(path_, std::string("reading the HDF5 reader's answer: ") +
                                            std::strerror(errno));
            }
            if (got == 0) return false;
            p += got;
            n -= static_cast<std::size_t>(got);
            waited = 0;
            last = std::chrono::steady_clock::now();
        }
        return true;
    }

    // Whether the helper is stopped now (state T or t in /proc/PID/stat).
    bool stopped() const {
        char name[64];
        std::snprintf(name, sizeof name, "/proc/%d/stat", static_cast<int>(pid_));
        const int fd = ::open(name, O_RDONLY | O_CLOEXEC);
        if (fd < 0) return false;
        char b[512];
        const ssize_t got = ::read(fd, b, sizeof b - 1);
        ::close(fd);
        if (got <= 0) return false;
        b[got] = '\0';
        const char* e = std::strrchr(b, ')');   // the command name may hold spaces and ')'
        return e && e[1] == ' ' && (e[2] == 'T' || e[2] == 't');
    }

    // Waits for the helper to end (after end of file) and describes how it ended.
    std::string ending() {
        const int st = reap();
        if (WIFSIGNALED(st)) return "crashed (" + signal_name(WTERMSIG(st)) + ")";
        if (WIFEXITED(st))
            return "stopped without an answer (exit status " + std::to_string(WEXITSTATUS(st)) +
                   ")";
        return "stopped without an answer";
    }

    int reap() {
        int st = 0;
        while (pid_ > 0 && ::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {}
        pid_ = -1;
        return st;
    }

private:
    std::string path_;
    pid_t pid_ = -1;
    int fd_ = -1;
};

// Reads the kError / kMeta payloads.
struct Cursor {
    const std::string& b;
    std::size_t i = 0;
    bool ok = true;
    std::uint64_t u64() {
        std::uint64_t v = 0;
        if (i + 8 > b.size()) {
            ok = false;
            return 0;
        }
        std::memcpy(&v, b.data() + i, 8);
        i += 8;
        return v;
    }
    double f64() {
        const std::uint64_t u = u64();
        double d;
        std::memcpy(&d, &u, 8);
        return d;
    }
    std::string str() {
        const std::uint64_t n = u64();
        if (!ok || n > b.size() - i) {
            ok = false;
            return {};
        }
        std::string s = b.substr(i, static_cast<std::size_t>(n));
        i += static_cast<std::size_t>(n);
        return s;
    }
};

std::vector<std::string> helper_args(const std::string& path, const ReadOptions& o) {
    std::vector<std::string> a{kMagic, path};
    auto add = [&a](const char* k, std::string v) {
        a.emplace_back(k);
        a.push_back(std::move(v));
    };
    if (!o.dataset.empty()) add("dataset", o.dataset);
    if (o.hdf5_column) add("column", std::to_string(*o.hdf5_column));
    if (o.rate_hz) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%a", *o.rate_hz);   // exact
        add("rate", buf);
    }
    if (o.unit) add("unit", std::string(unit_name(*o.unit)));
    if (o.time_unit) add("time-unit", std::string(unit_name(*o.time_unit)));
    if (o.gaps == GapPolicy::Interpolate) add("gaps", "interpolate");
    if (!o.label.empty()) add("label", o.label);
    return a;
}

// Reads the helper's frames; handles the ones every request shares (step, progress, errors).
class Frames {
public:
    Frames(Child& c, const std::string& path, const Progress* progress)
        : child_(c), path_(path), progress_(progress), timeout_(timeout_s()) {}

    InputError corrupt(const std::string& how) const {
        return InputError(path_, "the HDF5 library " + how + " while " + step_ +
                                     "; the file is corrupt (or not a complete HDF5 file)");
    }
    // Raw bytes of the current frame's payload (the samples of kSamples).
    void read(void* buf, std::size_t n) {
        if (!child_.read_exact(buf, n, progress_, timeout_, step_)) throw corrupt(child_.ending());
    }
    // The next frame that is not a step or progress frame: its type and length; kError and
    // kFailure are thrown. For kSamples the payload is left to read(); else it is in payload().
    std::pair<char, std::uint64_t> next() {
        while (true) {
            char head[9];
            read(head, sizeof head);
            std::uint64_t len;
            std::memcpy(&len, head + 1, 8);
            if (head[0] == kSamples) return {head[0], len};
            if (len > (std::uint64_t(1) << 24)) throw corrupt("sent a malformed answer");
            payload_.assign(static_cast<std::size_t>(len), '\0');
            if (len) read(payload_.data(), payload_.size());
            Cursor c{payload_};
            switch (head[0]) {
                case kStep:
                    step_ = payload_;
                    break;
                case kProgress:
                    report(progress_, "Loading", 0.8 * std::clamp(c.f64(), 0.0, 1.0));
                    break;
                case kError: {
                    std::string where = c.str(), detail = c.str();
                    if (!c.ok) throw corrupt("sent a malformed answer");
                    throw InputError(std::move(where), std::move(detail));
                }
                case kFailure:
                    throw InputError(path_, "cannot read the HDF5 file: " + payload_);
                default:
                    return {head[0], len};
            }
        }
    }
    const std::string& payload() const { return payload_; }
    void set_step(std::string s) { step_ = std::move(s); }

private:
    Child& child_;
    const std::string& path_;
    const Progress* progress_;
    double timeout_;
    std::string step_ = "starting the HDF5 reader";
    std::string payload_;
};

}   // namespace

std::optional<std::string> read_hdf5_string_attribute(const std::string& path,
                                                      const std::string& object,
                                                      const std::string& name,
                                                      const Progress* progress) {
    check_cancel(progress);
    if (!std::filesystem::exists(path)) throw InputError(path, "cannot open file: no such file");
    Child child(find_helper(path), {kMagic, path, "string-attribute", object, name}, path, -1);
    Frames frames(child, path, progress);
    const auto [type, len] = frames.next();
    if (type != kAttribute) throw frames.corrupt("sent a malformed answer");
    Cursor c{frames.payload()};
    const bool present = c.u64() != 0;
    std::string value = c.str();
    if (!c.ok || frames.next().first != kEnd) throw frames.corrupt("sent a malformed answer");
    child.reap();
    if (!present) return std::nullopt;
    return value;
}

std::vector<Answer> h5sandbox::run_queries(const std::string& path,
                                           const std::vector<Query>& queries,
                                           const Progress* progress) {
    check_cancel(progress);
    if (!std::filesystem::exists(path)) throw InputError(path, "cannot open file: no such file");
    std::vector<std::string> args{kMagic, path, "queries"};
    for (const auto& q : queries) {
        args.emplace_back(1, static_cast<char>(q.kind));
        args.push_back(q.object);
        args.push_back(q.name);
    }
    Child child(find_helper(path), args, path, -1);
    Frames frames(child, path, progress);
    std::vector<Answer> out(queries.size());
    std::size_t next = 0;
    while (true) {
        const auto [type, len] = frames.next();
        if (type == kEnd) break;
        if (type != kAnswer) throw frames.corrupt("sent a malformed answer");
        Cursor c{frames.payload()};
        const std::uint64_t index = c.u64(), status = c.u64();
        if (!c.ok || index != next || index >= queries.size() || status > 2)
            throw frames.corrupt("sent a malformed answer");
        const Query& q = queries[next];
        Answer& a = out[next++];
        if (status == 2) {
            a.failed = true;
            a.error_where = c.str();
            a.error_detail = c.str();
        } else if (status == 1) {
            a.present = true;
            if (q.kind == Query::kStringAttr) {
                a.text = c.str();
            } else if (q.kind == Query::kNumberAttr) {
                a.number = c.f64();
            } else {
                a.rows = c.u64();
                a.cols = c.u64();
                if (!c.ok || (q.kind == Query::kVector && a.cols != 1) ||
                    (a.cols && a.rows > (std::uint64_t(1) << 40) / a.cols))
                    throw frames.corrupt("sent a malformed answer");
                const auto [t2, bytes] = frames.next();
                if (t2 != kSamples || bytes != a.rows * a.cols * sizeof(double))
                    throw frames.corrupt("sent a malformed answer");
                a.data.resize(static_cast<std::size_t>(a.rows * a.cols));
                if (bytes) frames.read(a.data.data(), static_cast<std::size_t>(bytes));
            }
        }
        if (!c.ok) throw frames.corrupt("sent a malformed answer");
    }
    if (next != queries.size()) throw frames.corrupt("sent a malformed answer");
    child.reap();
    return out;
}

namespace {

Answer one(const std::string& path, Query::Kind kind, const std::string& object,
           const std::string& name = {}) {
    Answer a = std::move(run_queries(path, {{kind, object, name}}).front());
    if (a.failed) throw InputError(std::move(a.error_where), std::move(a.error_detail));
    return a;
}

}   // namespace

std::vector<std::vector<double>> h5sandbox::rows_of(const Answer& a) {
    std::vector<std::vector<double>> out(static_cast<std::size_t>(a.rows));
    const auto c = static_cast<std::ptrdiff_t>(a.cols);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i].assign(a.data.begin() + c * std::ptrdiff_t(i),
                      a.data.begin() + c * std::ptrdiff_t(i + 1));
    return out;
}

std::vector<double> read_hdf5_vector(const std::string& path, const std::string& dataset) {
    return one(path, Query::kVector, dataset).data;
}

std::vector<std::vector<double>> read_hdf5_matrix(const std::string& path,
                                                  const std::string& dataset) {
    return rows_of(one(path, Query::kMatrix, dataset));
}

std::optional<double> read_hdf5_number_attribute(const std::string& path, const std::string& object,
                                                 const std::string& name) {
    const Answer a = one(path, Query::kNumberAttr, object, name);
    if (!a.present) return std::nullopt;
    return a.number;
}

std::pair<std::vector<std::vector<double>>, std::vector<double>> read_hdf5_decomposition(
    const std::string& path) {
    auto answers = run_queries(
        path, {{Query::kMatrix, "/emd/imfs", {}}, {Query::kVector, "/emd/residue", {}}});
    for (auto& a : answers)
        if (a.failed) throw InputError(std::move(a.error_where), std::move(a.error_detail));
    auto imfs = rows_of(answers[0]);
    auto& residue = answers[1].data;
    for (const auto& m : imfs)
        if (m.size() != residue.size())
            throw InputError(path + ": dataset /emd/imfs",
                             "expected rows as long as /emd/residue (" +
                                 std::to_string(residue.size()) + " samples)");
    return {std::move(imfs), std::move(residue)};
}

Recording read_hdf5_recording(const std::string& path, const ReadOptions& opts,
                              const Progress* progress) {
    check_cancel(progress);
    if (!std::filesystem::exists(path)) throw InputError(path, "cannot open file: no such file");
    check_input_file_type(path);
    report(progress, "Loading", 0.0);
    // The samples come back in a memfd (no pipe round trips); the pipe carries the rest.
    struct Fd {
        int fd;
        ~Fd() {
            if (fd >= 0) ::close(fd);
        }
    } samples{::memfd_create("gyroprint-hdf5-samples", MFD_CLOEXEC)};
    std::vector<std::string> args = helper_args(path, opts);
    if (samples.fd >= 0) {
        args.emplace_back("samples-fd");
        args.emplace_back("3");
    }
    Child child(find_helper(path), args, path, samples.fd);
    Frames frames(child, path, progress);
    auto corrupt = [&](const std::string& how) { return frames.corrupt(how); };
    Recording rec;
    std::size_t next_channel = 0, total_samples = 0, received = 0;
    while (true) {
        const auto [type, len] = frames.next();
        if (type == kSamples) {
            if (next_channel >= rec.channels.size() ||
                len != rec.channels[next_channel].samples.size() * sizeof(double))
                throw corrupt("sent a malformed answer");
            auto& v = rec.channels[next_channel++].samples;
            // In slices, so that progress and cancellation keep working on big recordings.
            const std::size_t slice = std::size_t(1) << 20;
            for (std::size_t i = 0; i < v.size(); i += slice) {
                const std::size_t k = std::min(slice, v.size() - i);
                frames.read(v.data() + i, k * sizeof(double));
                received += k;
                report(
                    progress, "Loading",
                    0.8 + 0.2 * static_cast<double>(received) / static_cast<double>(total_samples));
            }
            continue;
        }
        Cursor c{frames.payload()};
        switch (type) {
            case kMeta: {
                rec.source = c.str();
                rec.label = c.str();
                rec.detected_profile = c.str();
                rec.sample_rate_hz = c.f64();
                rec.timing.has_time_column = c.u64() != 0;
                rec.timing.median_dt_s = c.f64();
                rec.timing.jitter_rms_s = c.f64();
                rec.timing.gaps_filled = static_cast<std::size_t>(c.u64());
                const std::uint64_t nw = c.u64();
                for (std::uint64_t i = 0; c.ok && i < nw; ++i)
                    rec.timing.warnings.push_back(c.str());
                const std::uint64_t nch = c.u64();
                for (std::uint64_t i = 0; c.ok && i < nch; ++i) {
                    Channel ch;
                    ch.name = c.str();
                    const auto unit = parse_rate_unit(c.str());
                    const std::uint64_t n = c.u64();
                    if (!unit || n > (std::uint64_t(1) << 40)) c.ok = false;
                    if (!c.ok) break;
                    ch.unit = *unit;
                    ch.samples.reserve(static_cast<std::size_t>(n));
                    advise_huge_pages(ch.samples.data(),
                                      static_cast<std::size_t>(n) * sizeof(double));
                    ch.samples.resize(static_cast<std::size_t>(n));
                    total_samples += static_cast<std::size_t>(n);
                    rec.channels.push_back(std::move(ch));
                }
                if (!c.ok) throw corrupt("sent a malformed answer");
                frames.set_step("sending the samples");
                break;
            }
            case kEnd: {
                if (rec.channels.empty()) throw corrupt("sent a malformed answer");
                child.reap();   // its memory is free before the samples are copied
                if (samples.fd >= 0 && next_channel == 0) {
                    struct stat st {};
                    if (::fstat(samples.fd, &st) != 0 ||
                        std::uint64_t(st.st_size) != std::uint64_t(total_samples) * 8)
                        throw corrupt("sent a malformed answer");
                    std::uint64_t off = 0;
                    const std::size_t slice = std::size_t(1) << 20;   // samples per pread
                    for (auto& ch : rec.channels) {
                        for (std::size_t i = 0; i < ch.samples.size(); i += slice) {
                            check_cancel(progress);
                            const std::size_t bytes =
                                std::min(slice, ch.samples.size() - i) * sizeof(double);
                            char* dst = reinterpret_cast<char*>(ch.samples.data() + i);
                            for (std::size_t done = 0; done < bytes;) {
                                const ssize_t r = ::pread(samples.fd, dst + done, bytes - done,
                                                          static_cast<off_t>(off + done));
                                if (r < 0 && errno == EINTR) continue;
                                if (r <= 0) throw corrupt("sent a malformed answer");
                                done += static_cast<std::size_t>(r);
                            }
                            off += bytes;
                            received += bytes / sizeof(double);
                            report(progress, "Loading",
                                   0.8 + 0.2 * static_cast<double>(received) /
                                             static_cast<double>(total_samples));
                        }
                    }
                    next_channel = rec.channels.size();
                }
                if (next_channel != rec.channels.size()) throw corrupt("sent a malformed answer");
                report(progress, "Loading", 1.0);
                return rec;
            }
            default:
                throw corrupt("sent a malformed answer");
        }
    }
}

}   // namespace gp
