#include "main/main_actions.hpp"

#include <QAction>
#include <QDockWidget>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QToolBar>

#include "app/app_identity.hpp"

namespace gp::ui {

namespace {

// A menu entry as the help names it: "&Open recording…" -> "Open recording".
QString plainText(QString text) {
    text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
    if (text.endsWith(QChar(0x2026))) text.chop(1);
    return text.trimmed();
}

void listShortcuts(const QMenu* menu, const QString& prefix, QStringList& lines) {
    for (const QAction* a : menu->actions()) {
        if (a->isSeparator()) continue;
        const QString path = prefix + QStringLiteral(" ▸ ") + plainText(a->text());
        if (a->menu()) {
            listShortcuts(a->menu(), path, lines);
            continue;
        }
        for (const QKeySequence& k : a->shortcuts())
            if (!k.isEmpty())
                lines << QStringLiteral("%1  %2").arg(k.toString(QKeySequence::NativeText), path);
    }
}

}   // namespace

QString shortcutHelp(const QMenuBar* bar) {
    QStringList lines;
    for (const QAction* a : bar->actions())
        if (a->menu()) listShortcuts(a->menu(), plainText(a->text()), lines);
    return lines.join(QLatin1Char('\n'));
}

QString MainActions::aboutText() {
    return QObject::tr(
               "Gyro characterisation by Allan variance, IEEE-952 noise coefficients and EMDAV "
               "fingerprints.") +
           QStringLiteral("\n\n") + versionText();
}

MainActions::MainActions(QMainWindow* window, const QList<QDockWidget*>& docks)
    : QObject(window), window_(window) {
    QMenuBar* bar = window->menuBar();
    auto* file = bar->addMenu(tr("&File"));
    open = file->addAction(tr("&Open recording…"));
    open->setShortcut(QKeySequence::Open);
    openDemo = file->addAction(tr("Open &demo recordings"));
    openBagFolder = file->addAction(tr("Open ROS 2 &bag folder…"));
    recentMenu = file->addMenu(tr("Open &recent"));
    file->addSeparator();
    save = file->addAction(tr("&Save results…"));
    save->setShortcut(QKeySequence::Save);
    save->setToolTip(
        tr("Save the analysis as a .gyroprint.h5 session (reopens without recomputing)"));
    closeDataset = file->addAction(tr("&Close dataset"));
    closeDataset->setShortcut(QKeySequence::Close);
    file->addSeparator();
    quit = file->addAction(tr("&Quit"));
    quit->setShortcut(QKeySequence::Quit);

    auto* an = bar->addMenu(tr("&Analysis"));
    run = an->addAction(tr("&Run"));
    run->setShortcut(Qt::Key_F5);
    runAll = an->addAction(tr("Run &all datasets"));
    runAll->setShortcut(Qt::SHIFT | Qt::Key_F5);
    runAllAxes = an->addAction(tr("Analyse all a&xes of this recording"));
    runAllAxes->setShortcut(Qt::CTRL | Qt::Key_F5);
    cancel = an->addAction(tr("&Cancel"));
    cancel->setShortcut(Qt::Key_Escape);
    an->addSeparator();
    nextLevel = an->addAction(tr("&Next level"));
    nextLevel->setShortcut(Qt::Key_BracketRight);
    previousLevel = an->addAction(tr("&Previous level"));
    previousLevel->setShortcut(Qt::Key_BracketLeft);
    recommendedLevel = an->addAction(tr("Select &recommended level"));
    recommendedLevel->setShortcut(Qt::CTRL | Qt::Key_L);

    auto* ex = bar->addMenu(tr("&Export"));
    auto exportAction = [&](const QString& text, const char* kind, QKeySequence key = {}) {
        QAction* a = ex->addAction(text);
        if (!key.isEmpty()) a->setShortcut(key);
        exports.append({a, QLatin1String(kind)});
        return a;
    };
    QAction* exFp =
        exportAction(tr("&Fingerprint (3D view) PNG…"), "fingerprint", Qt::CTRL | Qt::Key_E);
    exportAction(tr("&Allan deviation chart PNG…"), "adev");
    exportAction(tr("&Coefficient charts PNG…"), "coefficients-png");
    exportAction(tr("&IMF chart PNG…"), "imf-png");
    exportAction(tr("&Noise share chart PNG…"), "share-png");
    exportAction(tr("Co&mparison ADEV chart PNG…"), "compare-png");
    ex->addSeparator();
    exportAction(tr("AV &matrix CSV…"), "av", Qt::CTRL | Qt::SHIFT | Qt::Key_M);
    exportAction(tr("C&oefficients CSV…"), "coefficients");
    exportAction(tr("IMF&s CSV…"), "imfs");
    exportAction(tr("&Denoised signal (CSV or HDF5)…"), "denoised",
                 Qt::CTRL | Qt::SHIFT | Qt::Key_D);
    ex->addSeparator();
    exportAction(tr("For &Kalibr / VINS (imu.yaml)…"), "kalibr");
    ex->addSeparator();
    exportAction(tr("&PDF report…"), "pdf", Qt::CTRL | Qt::Key_P);
    exportAction(tr("Comparison PDF &report (two gyros)…"), "compare-pdf");
    QAction* exRep =
        exportAction(tr("One-page &report PNG…"), "report", Qt::CTRL | Qt::SHIFT | Qt::Key_E);

    auto* view = bar->addMenu(tr("&View"));
    showFingerprint = view->addAction(tr("&Fingerprint"));
    showFingerprint->setShortcut(Qt::CTRL | Qt::Key_1);
    showCompare = view->addAction(tr("&Compare two gyros"));
    showCompare->setShortcut(Qt::CTRL | Qt::Key_2);
    resetCamera = view->addAction(tr("&Reset camera"));
    resetCamera->setShortcut(Qt::CTRL | Qt::Key_R);
    resetLayout = view->addAction(tr("Reset &layout"));
    view->addSeparator();
    for (auto* d : docks) view->addAction(d->toggleViewAction());

    auto* help = bar->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard shortcuts"), this, [this, bar] {
        QMessageBox::information(window_, tr("Keyboard shortcuts"), shortcutHelp(bar));
    });
    help->addAction(tr("&About Gyroprint"), this,
                    [this] { QMessageBox::about(window_, tr("About Gyroprint"), aboutText()); });

    auto* tb = window->addToolBar(tr("Main"));
    tb->setObjectName(QStringLiteral("mainToolbar"));
    tb->setMovable(false);
    tb->addAction(open);
    tb->addAction(run);
    tb->addAction(cancel);
    tb->addSeparator();
    tb->addAction(showFingerprint);
    tb->addAction(showCompare);
    tb->addSeparator();
    tb->addAction(exFp);
    tb->addAction(exRep);
}

}   // namespace gp::ui
