#pragma once
// Helpers shared by the GUI tests that drive the real main window (tst_main_window,
// tst_main_window_cancel, tst_gui_finish): options without QSettings, waiting for idle, the demo
// recordings, and a watcher that records and closes every modal dialog a user would see.
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QStringList>
#include <QTimer>
#include <QtTest>

#include "main/main_window.hpp"

namespace gp::ui::test {

inline const QString kFog = QStringLiteral(GYROPRINT_DEMO_DIR "/fog_demo.csv");
inline const QString kMems = QStringLiteral(GYROPRINT_DEMO_DIR "/mems_demo.csv");

// No QSettings read or written (window state, analysis settings, recent files).
inline MainWindow::Options testOptions() {
    MainWindow::Options o;
    o.persist = false;
    return o;
}

// busy() covers queued loads, the load in flight, the running analysis and queued analyses.
inline bool waitIdle(MainWindow& w, int ms = 180000) {
    QElapsedTimer t;
    t.start();
    while (w.busy() && t.elapsed() < ms) QTest::qWait(20);
    QTest::qWait(50);
    return !w.busy();
}

// Shows the window at `size`, opens the FOG demo and waits for its analysis.
inline bool showWithFog(MainWindow& w, QSize size) {
    w.setSuppressDialogs(true);
    w.resize(size);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return false;
    w.openFiles({kFog}, false);
    return waitIdle(w);
}

// Polls for the application's modal dialogs as a user would handle them: message boxes are
// recorded ("title\ntext") and closed with their default button; the import dialog is accepted
// with OK (counted), or, when its OK is disabled (the file needs a setting it does not give),
// its hint is recorded and it is cancelled; any other dialog is recorded by class and rejected.
class DialogWatcher : public QObject {
public:
    QStringList boxes;
    QStringList others;
    QStringList blockedImports;   // the hints of import dialogs whose OK was disabled
    int importDialogs = 0;
    DialogWatcher() {
        timer_.setInterval(15);
        connect(&timer_, &QTimer::timeout, this, [this] { poll(); });
        timer_.start();
    }

private:
    void poll() {
        QWidget* m = QApplication::activeModalWidget();
        if (!m || !m->isVisible()) return;
        if (auto* box = qobject_cast<QMessageBox*>(m)) {
            boxes << box->windowTitle() + QLatin1Char('\n') + box->text();
            if (auto* b = box->defaultButton())
                b->click();
            else
                box->done(0);
            return;
        }
        if (m->objectName() == QLatin1String("importDialog")) {
            ++importDialogs;
            if (auto* bb = m->findChild<QDialogButtonBox*>())
                if (auto* ok = bb->button(QDialogButtonBox::Ok)) {
                    if (!ok->isEnabled()) {
                        auto* hint = m->findChild<QLabel*>(QStringLiteral("importHint"));
                        blockedImports
                            << (hint ? hint->text() : QStringLiteral("(OK disabled, no hint)"));
                        if (auto* d = qobject_cast<QDialog*>(m)) d->reject();
                        return;
                    }
                    ok->click();
                    return;
                }
        }
        others << QString::fromLatin1(m->metaObject()->className());
        if (auto* d = qobject_cast<QDialog*>(m)) d->reject();
    }
    QTimer timer_;
};

}   // namespace gp::ui::test
