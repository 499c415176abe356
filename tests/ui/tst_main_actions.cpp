// The menus without a whole window: the keyboard help is generated from the actions' own
// shortcuts (every one listed, with its menu path), and the recent files menu keeps ten
// files, newest first, once each, with Ctrl+Alt+1..9.
#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "main/main_actions.hpp"
#include "main/recent_files.hpp"

using namespace gp::ui;

class TestMainActions : public QObject {
    Q_OBJECT
    QTemporaryDir profile_;

private slots:
    void initTestCase() {
        QVERIFY(profile_.isValid());
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, profile_.path());
    }

    void shortcutHelpListsEveryShortcut() {
        QMainWindow w;
        auto* dock = new QDockWidget(QStringLiteral("Dock"), &w);
        MainActions a(&w, {dock});
        const QString help = shortcutHelp(w.menuBar());
        QVERIFY(help.contains(QStringLiteral("File ▸ Open recording")));
        QVERIFY(help.contains(QStringLiteral("Analysis ▸ Run")));
        QVERIFY(help.contains(QStringLiteral("Export ▸ PDF report")));
        QVERIFY(!help.contains(QLatin1Char('&')));
        QVERIFY(!help.contains(QChar(0x2026)));
        int withShortcut = 0;
        for (QAction* m : w.menuBar()->actions())
            for (QAction* x : m->menu()->actions())
                if (!x->shortcut().isEmpty()) {
                    ++withShortcut;
                    QVERIFY2(help.contains(x->shortcut().toString(QKeySequence::NativeText) +
                                           QStringLiteral("  ")),
                             qPrintable(x->text()));
                }
        QCOMPARE(help.count(QLatin1Char('\n')) + 1, withShortcut);
        // A new shortcut shows up without touching the help.
        a.resetLayout->setShortcut(Qt::CTRL | Qt::Key_K);
        QVERIFY(
            shortcutHelp(w.menuBar())
                .contains(QKeySequence(Qt::CTRL | Qt::Key_K).toString(QKeySequence::NativeText) +
                          QStringLiteral("  View ▸ Reset layout")));
        QCOMPARE(a.exports.size(),
                 14);   // every kind of the table but "results" (File ▸ Save results)
    }

    void recentFiles() {
        QMenu menu;
        RecentFiles r(&menu, true);
        QSettings().remove(QStringLiteral("recent/files"));
        for (int i = 0; i < 12; ++i) r.add(QStringLiteral("/data/f%1.csv").arg(i));
        r.add(QStringLiteral("/data/f5.csv"));
        const QStringList files = r.files();
        QCOMPARE(files.size(), RecentFiles::kMax);
        QCOMPARE(files.front(), QStringLiteral("/data/f5.csv"));
        QCOMPARE(files.count(QStringLiteral("/data/f5.csv")), 1);
        QCOMPARE(files.at(1), QStringLiteral("/data/f11.csv"));
        QCOMPARE(menu.actions().size(), RecentFiles::kMax);
        QCOMPARE(menu.actions().front()->shortcut(), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_1));
        QVERIFY(menu.actions().back()->shortcut().isEmpty());   // the tenth has no key
        QSignalSpy open(&r, &RecentFiles::openRequested);
        menu.actions().front()->trigger();
        QCOMPARE(open.count(), 1);
        QCOMPARE(open.at(0).at(0).toString(), QStringLiteral("/data/f5.csv"));

        QMenu off;
        RecentFiles none(&off, false);   // not persisting: nothing read, the menu disabled
        none.refresh();
        QVERIFY(none.files().isEmpty());
        QVERIFY(!off.isEnabled());
    }
};

QTEST_MAIN(TestMainActions)
#include "tst_main_actions.moc"
