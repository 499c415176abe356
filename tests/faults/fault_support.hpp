#pragma once
// What the fault-injection tests share: running gyroprint-cli under a fault (a file size
// limit that makes every write past it fail as on a full disk, data on standard input, a
// signal), small recordings, and the root-only private mount namespace.
#include <QByteArray>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QStringList>

#include <csignal>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "synthetic.hpp"

namespace gp::fault {

struct Run {
    bool finished = false;   // false = still running at the timeout (killed)
    bool crashed = false;    // ended by a signal
    int status = -1;
    qint64 ms = 0;
    QByteArray out, err;
};

struct Fault {
    qint64 file_size_limit =
        0;   // RLIMIT_FSIZE in bytes (0 = none); SIGXFSZ ignored so writes fail with EFBIG
    bool feed_stdin = false;
    QByteArray stdin_data;
    int timeout_ms = 120000;
    QStringList env;   // NAME=VALUE set in the child's environment
};

inline Run run(const QString& program, const QStringList& args, const Fault& f = {}) {
    Run r;
    QProcess p;
    p.setChildProcessModifier([lim = f.file_size_limit] {
        if (lim > 0) {
            ::signal(SIGXFSZ, SIG_IGN);
            struct rlimit rl {
                static_cast<rlim_t>(lim), static_cast<rlim_t>(lim)
            };
            ::setrlimit(RLIMIT_FSIZE, &rl);
        }
    });
    if (!f.env.isEmpty()) {
        auto e = QProcessEnvironment::systemEnvironment();
        for (const QString& kv : f.env)
            e.insert(kv.section(QLatin1Char('='), 0, 0), kv.section(QLatin1Char('='), 1));
        p.setProcessEnvironment(e);
    }
    QElapsedTimer t;
    t.start();
    p.start(program, args);
    if (!p.waitForStarted(10000)) return r;
    if (f.feed_stdin) {
        p.write(f.stdin_data);
        p.closeWriteChannel();
    }
    if (!p.waitForFinished(f.timeout_ms)) {
        p.kill();
        p.waitForFinished(5000);
        r.err = p.readAllStandardError();
        return r;
    }
    r.ms = t.elapsed();
    r.finished = true;
    r.crashed = p.exitStatus() == QProcess::CrashExit;
    r.status = r.crashed ? -1 : p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

inline Run cli(const QStringList& args, const Fault& f = {}) {
    return run(QStringLiteral(GYROPRINT_CLI), args, f);
}

// gyroprint-cli under an address-space limit (prlimit --as), so that an allocation of the size
// a hostile file declares fails instead of filling the machine. Sanitizer builds reserve
// terabytes of shadow memory, so there the limit is left out.
inline Run cli_with_memory_limit(qint64 bytes, const QStringList& args, Fault f = {}) {
#ifdef GYROPRINT_SANITIZE
    (void)bytes;
    return cli(args, f);
#else
    return run(QStringLiteral("prlimit"),
               QStringList{"--as=" + QString::number(bytes), GYROPRINT_CLI} + args, f);
#endif
}

// "time [s],gyro_x [deg/s]" at 100 Hz, white noise.
inline QByteArray recording_text(std::size_t n, std::uint64_t seed) {
    QByteArray text = "time [s],gyro_x [deg/s]\n";
    const auto x = gp::test::white_noise(n, seed);
    char line[64];
    for (std::size_t i = 0; i < n; ++i) {
        std::snprintf(line, sizeof line, "%.2f,%.9f\n", double(i) / 100.0, 0.05 * x[i]);
        text += line;
    }
    return text;
}

inline QString write_file(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return {};
    f.write(bytes);
    return path;
}

inline QByteArray read_all(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Files of a folder that look like temporary files of any of our writers.
inline QStringList temporary_files(const QString& dir) {
    QStringList out;
    for (const QString& n : QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::System))
        if (n.contains(".tmp")) out << n;
    return out;
}

// Root with a working `unshare`: the cases that need device nodes or a tmpfs run in a private
// mount namespace, so that nothing outside it can be touched.
inline bool can_use_private_mounts() {
    if (::geteuid() != 0) return false;
    return QProcess::execute(QStringLiteral("unshare"),
                             {"--mount", "--propagation", "private", "true"}) == 0;
}

inline Run in_private_mounts(const QString& script, const QStringList& args, const Fault& f = {}) {
    return run(QStringLiteral("unshare"),
               QStringList{"--mount", "--propagation", "private", "sh", "-c", script, "sh"} + args,
               f);
}

}   // namespace gp::fault
