#pragma once
// File ▸ Open recent: the last ten files opened or saved, newest first, kept in QSettings
// (recent/files); Ctrl+Alt+1..9 open the first nine.
#include <QObject>
#include <QString>
#include <QStringList>

QT_BEGIN_NAMESPACE
class QMenu;
QT_END_NAMESPACE

namespace gp::ui {

class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMax = 10;
    // `persist` false: nothing is read or written and the menu stays empty (disabled).
    RecentFiles(QMenu* menu, bool persist, QObject* parent = nullptr);
    void add(const QString& path);   // to the front (once), then the menu is rebuilt
    QStringList files() const;
    void refresh();   // the menu from QSettings

signals:
    void openRequested(const QString& path);

private:
    QMenu* menu_;
    bool persist_;
};

}   // namespace gp::ui
