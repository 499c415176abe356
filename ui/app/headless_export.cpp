#include "app/headless_export.hpp"

#include <QApplication>
#include <QFileInfo>
#include <QTimer>
#include <iostream>
#include <vector>

#include "gyroprint/io/output_guard.hpp"
#include "gyroprint/io/ros_bag.hpp"
#include "main/main_window.hpp"
#include "session/analysis_runner.hpp"

namespace gp::ui {
namespace {

struct KindName {
    const char* cli;      // --export KIND
    const char* window;   // MainWindow::exportKinds()
};
constexpr KindName kKinds[] = {{"coefficients", "coefficients"},
                               {"av", "av"},
                               {"imfs", "imfs"},
                               {"denoised", "denoised"},
                               {"fingerprint-png", "fingerprint"},
                               {"report-pdf", "pdf"}};

struct Export {
    QString kind, windowKind, path;
};

void fail(const QString& msg) { std::cerr << "gyroprint: " << msg.toStdString() << std::endl; }

}   // namespace

QStringList headlessExportKinds() {
    QStringList out;
    for (const auto& k : kKinds) out << QLatin1String(k.cli);
    return out;
}

int runHeadlessExports(const QStringList& files, const QStringList& specs) {
    if (files.size() != 1) {
        fail(QStringLiteral("--export needs exactly one recording or results file, got %1")
                 .arg(files.size()));
        return 2;
    }
    const QString input = files.front();
    const QFileInfo in(input);
    if (!in.isFile() && !(in.isDir() && gp::looks_like_bag(input.toStdString()))) {
        fail(QStringLiteral("%1: no such file").arg(input));
        return 1;
    }
    std::vector<Export> exports;
    for (const QString& spec : specs) {
        const qsizetype eq = spec.indexOf(QLatin1Char('='));
        const QString kind = eq < 0 ? spec : spec.left(eq),
                      path = eq < 0 ? QString() : spec.mid(eq + 1);
        const KindName* k = nullptr;
        for (const auto& c : kKinds)
            if (kind == QLatin1String(c.cli)) k = &c;
        if (!k || path.isEmpty()) {
            fail(QStringLiteral("--export %1: expected KIND=PATH with KIND one of %2")
                     .arg(spec, headlessExportKinds().join(QStringLiteral(", "))));
            return 2;
        }
        const QFileInfo out(path);
        try {
            // The core's guard: canonical path, device and inode, bag folders with their files.
            check_outputs_are_not_inputs({{path.toStdString(), "--export " + kind.toStdString()}},
                                         {input.toStdString()});
        } catch (const OutputIsInputError& e) {
            fail(QString::fromStdString(e.what()));
            return 2;
        }
        for (const auto& e : exports)
            if (QFileInfo(e.path).absoluteFilePath() == out.absoluteFilePath()) {
                fail(QStringLiteral("--export %1: %2 is already the output of --export %3")
                         .arg(spec, path, e.kind));
                return 2;
            }
        exports.push_back({kind, QLatin1String(k->window), path});
    }

    MainWindow::Options opts;
    opts.persist = false;       // nothing of this run is remembered
    opts.readSettings = true;   // but it analyses with what the user saved
    MainWindow w(opts);
    w.setSuppressDialogs(true);
    w.resize(1600, 1000);
    w.show();

    int exitCode = -1;
    QObject::connect(&w, &MainWindow::loadFailed, &w, [&](const QString&, const QString& msg) {
        fail(msg);
        exitCode = 1;
    });
    QObject::connect(&w, &MainWindow::analysisFailed, &w, [&](int, const QString& msg) {
        fail(QStringLiteral("analysis failed: %1").arg(msg));
        exitCode = 1;
    });
    bool done = false;
    QObject::connect(&w, &MainWindow::idle, &w, [&] {
        if (done) return;
        done = true;
        const auto& all = w.datasets()->all();
        if (exitCode < 0 && all.empty()) {
            fail(QStringLiteral("%1: could not be loaded").arg(input));
            exitCode = 1;
        }
        if (exitCode < 0 && !all.front()->result) {
            fail(QStringLiteral("%1: no analysis result (%2)").arg(input, all.front()->status));
            exitCode = 1;
        }
        if (exitCode >= 0) {
            QApplication::exit(exitCode);
            return;
        }
        // The views take the result on the next turns of the event loop; the 3D view needs
        // them before it can render.
        QTimer::singleShot(0, &w, [&w, &exports, id = all.front()->id] {
            QApplication::processEvents();
            w.setCurrentDataset(id);
            for (const auto& e : exports) {
                const QString err = w.exportNow(e.windowKind, e.path);
                if (!err.isEmpty()) {
                    fail(QStringLiteral("--export %1=%2: %3").arg(e.kind, e.path, err));
                    QApplication::exit(1);
                    return;
                }
                std::cout << "gyroprint: wrote " << e.path.toStdString() << " ("
                          << e.kind.toStdString() << ")" << std::endl;
            }
            QApplication::exit(0);
        });
    });
    QTimer::singleShot(15 * 60 * 1000, &w, [&] {
        fail(QStringLiteral("timed out waiting for the analysis"));
        QApplication::exit(3);
    });
    w.openFiles({input}, false);
    const int rc = QApplication::exec();
    w.runner()->cancelAll();
    w.runner()->waitForWorkers();
    return rc;
}

}   // namespace gp::ui
