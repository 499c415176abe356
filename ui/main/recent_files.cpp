#include "main/recent_files.hpp"

#include "session/display_text.hpp"

#include <QAction>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QSettings>

namespace gp::ui {

namespace {
const QString kKey = QStringLiteral("recent/files");
}

RecentFiles::RecentFiles(QMenu* menu, bool persist, QObject* parent)
    : QObject(parent), menu_(menu), persist_(persist) {}

QStringList RecentFiles::files() const {
    return persist_ ? QSettings().value(kKey).toStringList() : QStringList();
}

void RecentFiles::add(const QString& path) {
    if (!persist_) return;
    QSettings qs;
    QStringList r = qs.value(kKey).toStringList();
    r.removeAll(path);
    r.prepend(path);
    while (r.size() > kMax) r.removeLast();
    qs.setValue(kKey, r);
    refresh();
}

void RecentFiles::refresh() {
    menu_->clear();
    const QStringList r = files();
    int i = 1;
    for (const auto& p : r) {
        auto* a =
            menu_->addAction(QStringLiteral("&%1 %2").arg(i % 10).arg(QFileInfo(p).fileName()),
                             this, [this, p] { emit openRequested(p); });
        a->setToolTip(plainToolTip(p));
        if (i <= 9) a->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key(Qt::Key_0 + i)));
        ++i;
    }
    menu_->setEnabled(!r.isEmpty());
}

}   // namespace gp::ui
