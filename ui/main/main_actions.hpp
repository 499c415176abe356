#pragma once
// The main window's menus, tool bar and their actions with the keyboard shortcuts. The window
// connects the actions to what they do; Help ▸ Keyboard shortcuts lists every shortcut of the
// menus as the actions have it, so the help cannot drift from the keys.
#include <QList>
#include <QObject>
#include <QString>
#include <utility>

QT_BEGIN_NAMESPACE
class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;
class QMenuBar;
QT_END_NAMESPACE

namespace gp::ui {

class MainActions : public QObject {
    Q_OBJECT
public:
    // Fills the menu bar and adds the tool bar of `window`; `docks` get their show/hide
    // actions in the View menu.
    MainActions(QMainWindow* window, const QList<QDockWidget*>& docks);

    // File
    QAction *open, *openDemo, *openBagFolder, *save, *closeDataset, *quit;
    QMenu* recentMenu;
    // Analysis
    QAction *run, *runAll, *runAllAxes, *cancel, *nextLevel, *previousLevel, *recommendedLevel;
    // Export: each action with its export kind (export_registry.hpp)
    QList<std::pair<QAction*, QString>> exports;
    // View
    QAction *showFingerprint, *showCompare, *resetCamera, *resetLayout;

    static QString aboutText();   // the About box: purpose, then versionText()

private:
    QMainWindow* window_;
};

// "Ctrl+O  File ▸ Open recording", one line per action with a shortcut, menus (and their
// submenus) in menu-bar order.
QString shortcutHelp(const QMenuBar* bar);

}   // namespace gp::ui
