#include "app/gui_app.hpp"
#include "app/app_identity.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QStyleHints>
#include <QTimer>
#include <cstdio>
#include <iostream>

#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
#include "fingerprint/vtk_surface_format.hpp"
#endif
#include "app/headless_export.hpp"
#include "export/exporters.hpp"
#include "gyroprint/io/ros_bag.hpp"
#include "main/compare_view.hpp"
#include "main/main_window.hpp"
#include "session/analysis_runner.hpp"

namespace gp::ui {

static int runCommandLine(QCoreApplication& core, QApplication* gui);

static void fail(const QString& msg) {
    std::cerr << "gyroprint: " << msg.toStdString() << std::endl;
}

// --help and --version answer without a display (a QCoreApplication, no window system).
static bool answersWithoutDisplay(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const QLatin1String a(argv[i]);
        if (a == QLatin1String("--")) return false;
        if (a == QLatin1String("-h") || a == QLatin1String("--help") ||
            a == QLatin1String("--help-all") || a == QLatin1String("-v") ||
            a == QLatin1String("--version"))
            return true;
    }
    return false;
}

int guiMain(int argc, char** argv) {
    if (answersWithoutDisplay(argc, argv)) {
        QCoreApplication app(argc, argv);
        QCoreApplication::setOrganizationName(QStringLiteral("Gyroprint"));
        QCoreApplication::setApplicationName(QStringLiteral("gyroprint"));
        QCoreApplication::setApplicationVersion(QStringLiteral(GYROPRINT_VERSION));
        return runCommandLine(app, nullptr);
    }
#ifdef GYROPRINT_HAVE_FINGERPRINT_VIEW
    installDefaultSurfaceFormat();
#endif
    QApplication app(argc, argv);
    configureApplication();
    QApplication::setStyle(QStringLiteral("Fusion"));
    return runCommandLine(app, &app);
}

// Parses the command line (in `core`); with `gui` null only --help and --version can run.
static int runCommandLine(QCoreApplication& core, QApplication* gui) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Gyroprint: gyro noise fingerprints by Allan variance and EMDAV."));
    parser.addHelpOption();
    QCommandLineOption version(
        {QStringLiteral("v"), QStringLiteral("version")},
        QStringLiteral("Print the version, commit, Qt, VTK and library versions and exit."));
    parser.addPositionalArgument(
        QStringLiteral("files"),
        QStringLiteral("Recordings to open (CSV/text, HDF5, ROS 2 bag folders, .db3, .mcap) or "
                       "saved results (.gyroprint.h5)."),
        QStringLiteral("[FILES...]"));
    QCommandLineOption demo(
        QStringLiteral("demo"),
        QStringLiteral("Open the bundled FOG and MEMS demo recordings and compare them."));
    QCommandLineOption shot(
        QStringLiteral("screenshot"),
        QStringLiteral("Load, analyse, write the window as PNG to <file> and exit."),
        QStringLiteral("file"));
    QCommandLineOption size(QStringLiteral("size"),
                            QStringLiteral("Window size for --screenshot (default 1600x1000)."),
                            QStringLiteral("WxH"), QStringLiteral("1600x1000"));
    QCommandLineOption view(
        QStringLiteral("view"),
        QStringLiteral(
            "Initial view: main or compare (default: compare with --demo or two files, else main); "
            "or one panel alone (with --screenshot the PNG shows only it): %1.")
            .arg(MainWindow::panelNames().join(QStringLiteral(", "))),
        QStringLiteral("view"));
    QCommandLineOption level(QStringLiteral("level"),
                             QStringLiteral("Level to highlight after the analysis."),
                             QStringLiteral("n"));
    QCommandLineOption exportOpt(
        QStringLiteral("export"),
        QStringLiteral(
            "Load FILE, analyse it with the saved settings (the defaults on a fresh profile), "
            "write "
            "KIND to PATH and exit; repeatable. KIND: %1. coefficients and av are byte-identical "
            "to gyroprint-cli emdav's coefficients.csv and av.csv.")
            .arg(headlessExportKinds().join(QStringLiteral(", "))),
        QStringLiteral("KIND=PATH"));
    parser.addOptions({version, demo, shot, size, view, level, exportOpt});
    parser.process(core);   // --help prints and exits here
    if (parser.isSet(version)) {
        std::cout << versionText().toStdString() << std::endl;
        return 0;
    }
    if (!gui) return 0;
    QApplication& app = *gui;

    const QStringList files = parser.positionalArguments();
    if (parser.isSet(exportOpt)) {
        if (parser.isSet(shot) || parser.isSet(demo)) {
            fail(QStringLiteral("--export cannot be combined with --screenshot or --demo"));
            return 2;
        }
        return runHeadlessExports(files, parser.values(exportOpt));
    }
    const bool screenshot = parser.isSet(shot);
    QSize winSize(1600, 1000);
    {
        const QStringList wh = parser.value(size).split(QLatin1Char('x'));
        bool okW = false, okH = false;
        if (wh.size() == 2) winSize = QSize(wh[0].toInt(&okW), wh[1].toInt(&okH));
        if (!okW || !okH || winSize.width() < 320 || winSize.height() < 240 ||
            winSize.width() > 8192 || winSize.height() > 8192) {
            fail(QStringLiteral("--size must be WxH with 320x240 <= size <= 8192x8192, got '%1'")
                     .arg(parser.value(size)));
            return 2;
        }
    }
    QString viewName = parser.value(view);
    const bool panelView = MainWindow::panelNames().contains(viewName);
    if (!viewName.isEmpty() && viewName != QLatin1String("main") &&
        viewName != QLatin1String("compare") && !panelView) {
        fail(QStringLiteral("--view must be 'main', 'compare' or a panel (%1), got '%2'")
                 .arg(MainWindow::panelNames().join(QStringLiteral(", ")), viewName));
        return 2;
    }
    // A path is openable when it is a file or a ROS 2 bag folder (metadata.yaml inside).
    auto openable = [](const QString& f) {
        return QFileInfo(f).isFile() ||
               (QFileInfo(f).isDir() && gp::looks_like_bag(f.toStdString()));
    };
    for (const auto& f : files) {
        if (!openable(f)) {
            fail(QStringLiteral("%1: no such file").arg(f));
            if (screenshot) return 1;
        }
    }
    if (screenshot && files.isEmpty() && !parser.isSet(demo)) {
        fail(QStringLiteral("--screenshot needs recordings to show: give FILES or --demo"));
        return 2;
    }

    MainWindow::Options opts;
    opts.persist = !screenshot;   // screenshots use the default layout and settings
    MainWindow w(opts);
    w.setSuppressDialogs(screenshot);
    if (screenshot) w.resize(panelView ? QSize(1600, 1000) : winSize);
    w.show();

    if (parser.isSet(demo) && !w.openDemo()) {
        fail(QStringLiteral(
            "the demo recordings (resources/demo/fog_demo.csv, mems_demo.csv) were not found; "
            "set GYROPRINT_DEMO_DIR"));
        if (screenshot) return 1;
    }
    QStringList existing;
    for (const auto& f : files)
        if (openable(f)) existing << f;
    w.openFiles(existing, false);

    const int total = int(existing.size()) + (parser.isSet(demo) ? 2 : 0);
    const bool compareView = viewName == QLatin1String("compare") ||
                             (viewName.isEmpty() && (parser.isSet(demo) || total == 2));
    // The difference surface needs the pair set up (on the compare tab), like the comparison.
    const bool pairNeeded = compareView || viewName == QLatin1String("difference");
    int exitCode = 0;
    bool failed = false;
    QObject::connect(&w, &MainWindow::loadFailed, &app, [&](const QString&, const QString& msg) {
        fail(msg);
        failed = true;
    });
    QObject::connect(&w, &MainWindow::analysisFailed, &app, [&](int, const QString& msg) {
        fail(QStringLiteral("analysis failed: %1").arg(msg));
        failed = true;
    });
    bool arranged = false;
    auto arrange = [&] {
        if (arranged) return;
        arranged = true;
        const auto& all = w.datasets()->all();
        if (pairNeeded && all.size() >= 2) w.compare(all[0]->id, all[1]->id);
        if (panelView && !pairNeeded && !all.empty()) w.setCurrentDataset(all[0]->id);
        if (panelView) w.showPanel(viewName);
        if (parser.isSet(level)) w.selectLevel(parser.value(level).toInt());
    };
    QObject::connect(&w, &MainWindow::idle, &app, [&] {
        arrange();
        if (!screenshot) return;
        if (failed || w.datasets()->all().empty()) {
            exitCode = 1;
            if (w.datasets()->all().empty() && !failed)
                fail(QStringLiteral("no recording could be loaded"));
            app.exit(exitCode);
            return;
        }
        for (const auto& d : w.datasets()->all()) {
            if (!d->result) {
                fail(QStringLiteral("%1: no analysis result (%2)").arg(d->path, d->status));
                app.exit(1);
                return;
            }
        }
        // Let the GL views paint at their final size, then compose and save.
        // A single panel renders itself at the size; the window keeps the default 1600x1000 layout.
        const QSize windowSize = panelView ? QSize(1600, 1000) : winSize;
        if (w.size() != windowSize) w.resize(windowSize);
        QTimer::singleShot(800, &app, [&] {
            QApplication::processEvents();
            QString why;
            QImage img = panelView ? w.renderPanel(viewName, winSize, &why) : w.renderWindow();
            if (img.isNull()) {
                fail(QStringLiteral("--view %1: %2").arg(viewName, why));
                app.exit(1);
                return;
            }
            if (img.size() != winSize) {
                // The layout's minimum size is larger than asked: scale to the requested size.
                std::cerr << "gyroprint: note: the window needs at least " << img.width() << "x"
                          << img.height() << "; the screenshot is scaled to the requested size"
                          << std::endl;
                img = img.scaled(winSize, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
            }
            const QString err = writePng(img, parser.value(shot));
            if (!err.isEmpty()) {
                fail(err);
                app.exit(1);
                return;
            }
            std::cout << "gyroprint: wrote " << parser.value(shot).toStdString() << " ("
                      << img.width() << "x" << img.height() << ")" << std::endl;
            app.exit(0);
        });
    });
    if (screenshot) {
        QTimer::singleShot(15 * 60 * 1000, &app, [&] {
            fail(QStringLiteral("timed out waiting for the analysis"));
            app.exit(3);
        });
        if (total == 0) {
            fail(QStringLiteral("nothing to show"));
            return 1;
        }
    }
    const int rc = app.exec();
    w.runner()->cancelAll();
    w.runner()->waitForWorkers();
    return rc;
}

}   // namespace gp::ui
