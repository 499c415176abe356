// The export table without a whole window: every kind has a name, a suggested file with a
// suffix its filter accepts, images a size, kinds are unique; and every kind builds and
// writes its file from panels that show an analysed recording (the comparison kinds refuse
// while there is no pair).
#include <QFileInfo>
#include <QMainWindow>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "charts/adev_chart.hpp"
#include "charts/coefficient_charts.hpp"
#include "charts/imf_viewer.hpp"
#include "charts/noise_share_chart.hpp"
#include "export/export_registry.hpp"
#include "main/compare_view.hpp"
#include "main/dock_layout.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/load_queue.hpp"
#include "main/panel_renderer.hpp"
#include "main/selection_model.hpp"
#include "session/analysis_runner.hpp"
#include "session/surface_grid.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/settings_panel.hpp"

using namespace gp::ui;

class TestExportRegistry : public QObject {
    Q_OBJECT
private slots:
    void everyKindIsComplete() {
        QStringList seen;
        for (const ExportKind& k : exportTable()) {
            const QString kind = QLatin1String(k.kind);
            QVERIFY2(!seen.contains(kind), qPrintable(kind));
            seen << kind;
            QVERIFY2(!k.name().isEmpty(), qPrintable(kind));
            QVERIFY2(k.build != nullptr, qPrintable(kind));
            const QString file = QLatin1String(k.fileName);
            const QString suffix = QFileInfo(file).suffix();
            QVERIFY2(!suffix.isEmpty(), qPrintable(kind));
            QVERIFY2(k.dialogFilter().contains(QStringLiteral("*.") + suffix) ||
                         k.dialogFilter().contains(QStringLiteral(".") + suffix + QLatin1Char(')')),
                     qPrintable(kind));
            QCOMPARE(k.image(), suffix == QLatin1String("png"));
            if (k.image()) QVERIFY(!k.size.isEmpty());
            QCOMPARE(findExport(kind), &k);
        }
        QCOMPARE(exportKinds(), seen);
        QVERIFY(findExport(QStringLiteral("no-such-kind")) == nullptr);
    }

    void everyKindBuildsAndWrites() {
        QMainWindow window;
        DatasetModel model;
        SelectionModel selection;
        Panels panels;
        panels.fingerprint = new FingerprintPane(&window);
        panels.compare = new CompareView(&model, &window);
        DockLayout docks(&window, &model, panels);
        window.setCentralWidget(panels.fingerprint);
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        PanelRenderer renderer(&window, panels, &model, &selection);

        const LoadOutcome out = readLoad({QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv"),
                                          {},
                                          LoadRequest::Kind::Recording,
                                          {}},
                                         nullptr);
        QVERIFY2(out.error.isEmpty(), qPrintable(out.error));
        auto d = model.add(out.rec, {}, QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv"));
        AnalysisRunner runner;
        QSignalSpy idle(&runner, &AnalysisRunner::idle);
        runner.enqueue(d, panels.settings->settings());
        QVERIFY(idle.wait(300000));
        QVERIFY(d->result);
        selection.setDataset(d->id);
        const DisplayUnits u = panels.settings->settings().display;
        panels.fingerprint->setSurface(surfaceFromResult(*d->result, u), QStringLiteral("fog"));
        panels.adev->setDataset(d, u);
        panels.coeffs->setDataset(d, u);
        panels.imf->setDataset(d, u);
        panels.share->setDataset(d);
        panels.table->setDataset(d);

        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QStringList recent;
        const ExportContext ctx{panels,    &model,        &selection,
                                &renderer, window.font(), [&](const QString& p) { recent << p; }};
        for (const ExportKind& k : exportTable()) {
            const QString kind = QLatin1String(k.kind);
            QString name = QLatin1String(k.fileName);
            if (name.contains(QLatin1String("%1"))) name = name.arg(QStringLiteral("fog"));
            const QString path = dir.filePath(name);
            QString error;
            auto job =
                buildExport(ctx, kind, path, k.image() ? QSize(400, 300) : QSize(), 1, &error);
            if (k.comparison() && !panels.compare->ready()) {   // no pair to compare
                QVERIFY2(!job && error.contains(QStringLiteral("comparison")),
                         qPrintable(kind + QStringLiteral(": ") + error));
                continue;
            }
            QVERIFY2(job, qPrintable(kind + QStringLiteral(": ") + error));
            QCOMPARE(job->what(), k.name());
            const QString err = job->runNow();
            QVERIFY2(err.isEmpty(), qPrintable(kind + QStringLiteral(": ") + err));
            QVERIFY2(QFileInfo(path).size() > 0, qPrintable(kind));
        }
        QCOMPARE(recent.size(), 1);   // the results file
        QString error;
        QVERIFY(!buildExport(ctx, QStringLiteral("no-such-kind"), dir.filePath(QStringLiteral("x")),
                             {}, 0, &error));
        QVERIFY(error.contains(QStringLiteral("no-such-kind")));
    }

    void refusesWithoutResult() {
        QMainWindow window;
        DatasetModel model;
        SelectionModel selection;
        Panels panels;
        panels.fingerprint = new FingerprintPane(&window);
        panels.compare = new CompareView(&model, &window);
        DockLayout docks(&window, &model, panels);
        PanelRenderer renderer(&window, panels, &model, &selection);
        const ExportContext ctx{panels, &model, &selection, &renderer, window.font(), {}};
        QTemporaryDir dir;
        for (const QString& kind :
             {QStringLiteral("av"), QStringLiteral("fingerprint"), QStringLiteral("pdf")}) {
            QString error;
            QVERIFY(!buildExport(ctx, kind, dir.filePath(kind), {}, 0, &error));
            QVERIFY2(error.contains(QStringLiteral("run")), qPrintable(error));
        }
    }
};

QTEST_MAIN(TestExportRegistry)
#include "tst_export_registry.moc"
