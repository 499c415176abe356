#pragma once
// Turning paths into load requests: the open dialogs, the import and bag dialogs a path may
// need, drag and drop. What cannot be opened is refused with the reason; the reading itself is
// the LoadQueue's.
#include <QObject>
#include <QStringList>

#include "main/load_queue.hpp"
#include "widgets/import_dialog.hpp"

class QDropEvent;
class QMimeData;
class QWidget;

namespace gp::ui {

class FileOpener : public QObject {
    Q_OBJECT
public:
    // `persist`: remember the folder of the last dialog.
    FileOpener(QWidget* window, LoadQueue* loads, bool persist);

    // `interactive`: ask (import options, bag topic) where a person is there to answer; with
    // dialogs suppressed or not interactive, the remembered or default choices are used.
    void openFiles(const QStringList& paths, bool interactive);
    void openDialog();
    void openBagFolderDialog();
    bool openDemo();   // false when the demo recordings are not found
    void setSuppressDialogs(bool on) { suppressDialogs_ = on; }

    static bool acceptsDrag(const QMimeData* m);
    // Accepts the drop and opens its files once the drop event has returned (the import dialog
    // is modal); anything that is not a local file is refused.
    void drop(QDropEvent* e);

signals:
    // A path that cannot be opened: `status` for the status line, `message` the full reason;
    // `dialog`: a person asked for it and should see a message box.
    void refused(const QString& path, const QString& message, const QString& status, bool dialog);
    // Work that keeps a path waiting ("" = done), for the status line.
    void busy(const QString& what);

private:
    ImportPreview previewOffThread(const QString& path);
    QWidget* window_;
    LoadQueue* loads_;
    bool persist_;
    bool suppressDialogs_ = false;
};

// What can be opened, for the messages about what cannot.
QString openableKinds();
QString
findDemoDir();   // $GYROPRINT_DEMO_DIR, else share/gyroprint/demo or resources/demo beside the executable

}   // namespace gp::ui
