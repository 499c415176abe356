#pragma once
// Shared helpers of the io tests: files in a temporary folder and error expectations.
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <chrono>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "gyroprint/common/error.hpp"
#include "gyroprint/common/progress.hpp"

namespace iotest {

// Runs read(progress) and cancels the progress token from another thread `after` ms later.
// Returns the milliseconds from the cancel to read's gp::Cancelled, or -1 if it did not throw it.
inline double cancel_latency_ms(int after, const std::function<void(const gp::Progress*)>& read) {
    gp::CancelToken tok;
    gp::Progress prog;
    prog.cancel = &tok;
    std::atomic<long long> cancelled_at{0};
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(after));
        cancelled_at = std::chrono::steady_clock::now().time_since_epoch().count();
        tok.cancel();
    });
    bool got = false;
    try {
        read(&prog);
    } catch (const gp::Cancelled&) { got = true; }
    const double ms =
        double(std::chrono::steady_clock::now().time_since_epoch().count() - cancelled_at.load()) /
        1e6;
    canceller.join();
    return got ? ms : -1;
}

inline std::string write_file(const QTemporaryDir& dir, const std::string& name,
                              const std::string& content) {
    std::string path = dir.filePath(QString::fromStdString(name)).toStdString();
    std::ofstream out(path, std::ios::binary);
    out << content;
    return path;
}

// Runs f, expects an InputError whose where() ends with `where_suffix` and whose detail
// contains `detail_part`. Returns the full message ("" on failure, after QFAIL-like reporting).
inline std::string expect_input_error(const std::function<void()>& f,
                                      const std::string& where_suffix,
                                      const std::string& detail_part) {
    try {
        f();
    } catch (const gp::InputError& e) {
        const std::string w = e.where();
        bool where_ok =
            w.size() >= where_suffix.size() &&
            w.compare(w.size() - where_suffix.size(), where_suffix.size(), where_suffix) == 0;
        bool detail_ok = e.detail().find(detail_part) != std::string::npos;
        if (!where_ok || !detail_ok) {
            qWarning("unexpected error message: %s (wanted where ...%s, detail containing '%s')",
                     e.what(), where_suffix.c_str(), detail_part.c_str());
            return "";
        }
        return e.what();
    } catch (const std::exception& e) {
        qWarning("unexpected exception type: %s", e.what());
        return "";
    }
    qWarning("no exception thrown (wanted ...%s: %s)", where_suffix.c_str(), detail_part.c_str());
    return "";
}

}   // namespace iotest

#define EXPECT_INPUT_ERROR(expr, where_suffix, detail) \
    QVERIFY(!iotest::expect_input_error([&] { (void)(expr); }, where_suffix, detail).empty())
