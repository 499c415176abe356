#pragma once
// Runs the real gyroprint-cli (path from the GYROPRINT_CLI compile definition) as a user would
// and captures what it prints. Header-only because the test-support library is Qt-free.
#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace gp::test {

struct CliRun {
    int status = -1;   // exit code; -1 = crashed or timed out
    QByteArray out, err;
};

inline CliRun run_cli(const QStringList& args, int timeout_ms = 120000) {
    QProcess p;
    p.start(QStringLiteral(GYROPRINT_CLI), args);
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished(1000);
        return {};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

}   // namespace gp::test
