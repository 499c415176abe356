#include "gyroprint/io/atomic_write.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <optional>
#include <streambuf>
#include <sys/stat.h>
#include <unistd.h>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/temp_files.hpp"
#include "temp_write.hpp"

namespace gp {
namespace {

namespace fs = std::filesystem;

// An ostream buffer over a file descriptor that remembers the first write error.
class FdBuffer : public std::streambuf {
public:
    explicit FdBuffer(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
    ~FdBuffer() override { sync(); }
    int error() const { return error_; }

protected:
    int sync() override { return drain() ? 0 : -1; }
    int_type overflow(int_type c) override {
        if (!drain()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }

private:
    bool drain() {
        const char* p = pbase();
        while (p < pptr() && error_ == 0) {
            const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
            if (n < 0) {
                if (errno == EINTR) continue;
                error_ = errno;
            } else {
                p += n;
            }
        }
        setp(buf_, buf_ + sizeof buf_);
        return error_ == 0;
    }
    int fd_;
    int error_ = 0;
    char buf_[1 << 16];
};

std::string write_error(int err) {
    if (err == ENOSPC || err == EDQUOT)
        return std::string("write failed, the disk is full: ") + std::strerror(err);
    if (err == EFBIG)
        return std::string("write failed, the file is too large: ") + std::strerror(err);
    return std::string("write failed: ") + std::strerror(err);
}

// Streams `writer` into `fd`; throws InputError(where) on a write error.
void stream_to(int fd, const std::string& where, const std::function<void(std::ostream&)>& writer) {
    FdBuffer buf(fd);
    std::ostream out(&buf);
    writer(out);
    out.flush();
    if (buf.error() != 0) throw InputError(where, write_error(buf.error()));
    if (!out) throw InputError(where, "write failed");
}

// The descriptor of this process that `path` names, if it names one.
std::optional<int> own_descriptor(const std::string& path) {
    if (path == "-" || path == "/dev/stdout") return 1;
    if (path == "/dev/stderr") return 2;
    for (const std::string prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        if (path.compare(0, prefix.size(), prefix) != 0 || path.size() == prefix.size()) continue;
        const std::string n = path.substr(prefix.size());
        if (n.size() > 6 || n.find_first_not_of("0123456789") != std::string::npos)
            return std::nullopt;
        return std::stoi(n);
    }
    return std::nullopt;
}

// Opens a target that is written through: a descriptor of ours, a device or a FIFO.
// nullopt when the target is (or will be) a regular file, which is replaced atomically.
std::optional<int> open_write_through(const std::string& path, const std::string& target) {
    if (auto fd = own_descriptor(target)) return ::dup(*fd);
    struct stat st {};
    if (::stat(target.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return std::nullopt;
    if (S_ISDIR(st.st_mode)) throw InputError(path, "is a folder; expected a file name");
    const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0)
        throw InputError(path, std::string("cannot open for writing: ") + std::strerror(errno));
    return fd;
}

void close_checked(int fd, const std::string& where) {
    if (::close(fd) != 0 && errno != EINTR) throw InputError(where, write_error(errno));
}

void rename_over(const std::string& tmp, const std::string& target, const std::string& where) {
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw InputError(where, std::string("cannot replace file: ") + std::strerror(err));
    }
}

void sweep_folder_of(const std::string& target) {
    sweep_stale_temporary_files(fs::path(target).parent_path().string());
}

}   // namespace

namespace detail {

void write_new_file(const std::string& tmp, const std::string& where, std::optional<unsigned> mode,
                    const std::function<void(std::ostream&)>& writer) {
    const int fd =
        ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode.value_or(0666));
    if (fd < 0) throw InputError(where, std::string("cannot create file: ") + std::strerror(errno));
    try {
        if (mode) ::fchmod(fd, *mode);
        stream_to(fd, where, writer);
        // Durable before it takes the target's name: a crash after the rename finds it whole.
        if (::fsync(fd) != 0 && errno != EINVAL) throw InputError(where, write_error(errno));
    } catch (...) {
        ::close(fd);
        ::unlink(tmp.c_str());
        throw;
    }
    if (::close(fd) != 0 && errno != EINTR) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw InputError(where, write_error(err));
    }
}

std::optional<unsigned> existing_mode(const std::string& target) {
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
    return std::nullopt;
}

}   // namespace detail

std::string resolve_output_links(const std::string& path) {
    fs::path p(path);
    for (int hops = 0; hops < 40; ++hops) {
        // A descriptor's name ends the chain: what /proc shows behind it ("pipe:[1234]") is
        // not a path, and the descriptor is what is written.
        if (own_descriptor(p.string()) || p.string().rfind("/proc/", 0) == 0) return p.string();
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p.string();
        std::string link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 4096) + 1, '\0');
        const ssize_t n = ::readlink(p.c_str(), link.data(), link.size());
        if (n < 0) return p.string();
        link.resize(static_cast<std::size_t>(n));
        const fs::path next(link);
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
    throw InputError(path, "too many levels of symbolic links");
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& writer) {
    const std::string target = resolve_output_links(path);
    if (auto fd = open_write_through(path, target)) {
        try {
            stream_to(*fd, path, writer);
        } catch (...) {
            ::close(*fd);
            throw;
        }
        close_checked(*fd, path);
        return;
    }
    sweep_folder_of(target);
    const std::string tmp = temporary_path_for(target);
    TemporaryFile registered(tmp);
    detail::write_new_file(tmp, path, detail::existing_mode(target), writer);
    rename_over(tmp, target, path);
}

void write_path_atomically(const std::string& path,
                           const std::function<void(const std::string& tmp)>& writer) {
    const std::string target = resolve_output_links(path);
    if (auto fd = open_write_through(path, target)) {
        // The writer needs a seekable file: it is built in the temporary folder, then copied.
        ::close(*fd);
        const std::string tmp = temporary_path_for((fs::temp_directory_path() / "x").string());
        TemporaryFile registered(tmp);
        try {
            writer(tmp);
            const int in = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
            if (in < 0)
                throw InputError(
                    path, std::string("cannot read back the output: ") + std::strerror(errno));
            try {
                write_file_atomically(path, [&](std::ostream& out) {
                    char buf[1 << 16];
                    ssize_t n;
                    while ((n = ::read(in, buf, sizeof buf)) > 0) out.write(buf, n);
                });
            } catch (...) {
                ::close(in);
                throw;
            }
            ::close(in);
        } catch (...) {
            ::unlink(tmp.c_str());
            throw;
        }
        ::unlink(tmp.c_str());
        return;
    }
    sweep_folder_of(target);
    const auto mode = detail::existing_mode(target);
    const std::string tmp = temporary_path_for(target);
    TemporaryFile registered(tmp);
    try {
        writer(tmp);
        const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0)
            throw InputError(path,
                             std::string("cannot open the written file: ") + std::strerror(errno));
        if (mode) ::fchmod(fd, *mode);
        const int synced = ::fsync(fd);
        const int err = errno;
        ::close(fd);
        if (synced != 0 && err != EINVAL) throw InputError(path, write_error(err));
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
    rename_over(tmp, target, path);
}

}   // namespace gp
