#include "main/file_opener.hpp"

#include <QApplication>
#include <QCoreApplication>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>
#include <QDir>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMimeData>
#include <QSettings>

#include "gyroprint/io/ros_bag.hpp"
#include "session/display_text.hpp"
#include "session/session_file.hpp"
#include "widgets/bag_dialog.hpp"
#include "widgets/import_dialog.hpp"

namespace gp::ui {

QString openableKinds() {
    return QObject::tr(
        "Gyroprint opens recordings (CSV, TSV or whitespace text; HDF5), saved results "
        "(.gyroprint.h5) and ROS 2 bags (folder, .db3, .mcap).");
}

QString findDemoDir() {
    QStringList candidates;
    const QString env = qEnvironmentVariable("GYROPRINT_DEMO_DIR");
    if (!env.isEmpty()) candidates << env;
    const QString exe = QCoreApplication::applicationDirPath();
    candidates << exe + QStringLiteral("/../share/gyroprint/demo")
               << exe + QStringLiteral("/resources/demo")
               << exe + QStringLiteral("/../resources/demo")
               << exe + QStringLiteral("/../../resources/demo");
    for (const auto& c : candidates) {
        QDir d(c);
        if (d.exists(QStringLiteral("fog_demo.csv")) && d.exists(QStringLiteral("mems_demo.csv")))
            return d.canonicalPath();
    }
    return {};
}

FileOpener::FileOpener(QWidget* window, LoadQueue* loads, bool persist)
    : QObject(window), window_(window), loads_(loads), persist_(persist) {}

void FileOpener::openDialog() {
    QSettings qs;
    const QString dir = qs.value(QStringLiteral("recent/dir")).toString();
    const QStringList files =
        QFileDialog::getOpenFileNames(window_, tr("Open recordings"), dir,
                                      tr("Recordings and sessions (*.csv *.txt *.tsv *.dat *.h5 "
                                         "*.hdf5 *.gyroprint.h5 *.db3 *.mcap metadata.yaml);;"
                                         "Gyroprint results (*.gyroprint.h5);;ROS 2 bags (*.db3 "
                                         "*.mcap metadata.yaml);;All files (*)"));
    if (files.isEmpty()) return;
    if (persist_)
        qs.setValue(QStringLiteral("recent/dir"), QFileInfo(files.first()).absolutePath());
    openFiles(files, true);
}

void FileOpener::openBagFolderDialog() {
    QSettings qs;
    const QString dir = QFileDialog::getExistingDirectory(
        window_, tr("Open ROS 2 bag folder"), qs.value(QStringLiteral("recent/dir")).toString());
    if (dir.isEmpty()) return;
    if (persist_) qs.setValue(QStringLiteral("recent/dir"), QFileInfo(dir).absolutePath());
    openFiles({dir}, true);
}

bool FileOpener::openDemo() {
    const QString dir = findDemoDir();
    if (dir.isEmpty()) return false;
    for (const char* name : {"/fog_demo.csv", "/mems_demo.csv"})
        loads_->enqueue(
            {dir + QLatin1String(name), ReadOptions{}, LoadRequest::Kind::Recording, {}});
    return true;
}

void FileOpener::openFiles(const QStringList& paths, bool interactive) {
    const bool ask = interactive && !suppressDialogs_;
    for (const auto& p : paths) {
        if (isHdf5File(p)) {   // recording or saved results: the worker's probe decides
            loads_->enqueue({p, ReadOptions{}, LoadRequest::Kind::Hdf5, {}});
            continue;
        }
        if (looks_like_bag(p.toStdString())) {
            QString topic;
            ReadOptions opts;
            if (ask) {
                BagDialog dlg(p, window_);
                if (!dlg.valid()) {
                    emit refused(p, dlg.error(), QString(), true);
                    continue;
                }
                if (dlg.exec() != QDialog::Accepted) continue;
                topic = dlg.topic();
                opts = dlg.options();
            } else {
                try {
                    topic = BagDialog::defaultTopic(list_bag_topics(p.toStdString()));
                } catch (...) {
                    // the reader names the problem
                }
            }
            loads_->enqueue({p, opts, LoadRequest::Kind::Bag, topic});
            continue;
        }
        ReadOptions opts;
        if (ask) {
            QPointer<FileOpener> alive(this);
            ImportPreview preview = previewOffThread(p);
            if (!alive) return;   // the window closed meanwhile
            ImportDialog dlg(p, std::move(preview), window_);
            if (!dlg.valid()) {
                emit refused(p,
                             tr("Cannot open %1:\n%2\n\n%3").arg(p, dlg.error(), openableKinds()),
                             tr("Cannot open %1").arg(p), true);
                continue;
            }
            if (dlg.exec() != QDialog::Accepted) continue;
            opts = dlg.options();
        } else if (auto o = ImportDialog::remembered(p)) {
            opts = *o;
        }
        loads_->enqueue({p, opts, LoadRequest::Kind::Recording, {}});
    }
}

ImportPreview FileOpener::previewOffThread(const QString& path) {
    // A slow share or a huge file must not freeze the window: the preview is read on a worker
    // while the event loop runs (the window repaints, its status says what is being read).
    QFutureWatcher<ImportPreview> watcher;
    QEventLoop loop;
    connect(&watcher, &QFutureWatcher<ImportPreview>::finished, &loop, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run([path] { return ImportDialog::readPreview(path); }));
    if (!watcher.isFinished()) {
        emit busy(
            tr("Reading the first lines of %1…").arg(displayText(QFileInfo(path).fileName())));
        QApplication::setOverrideCursor(Qt::BusyCursor);
        loop.exec(QEventLoop::ExcludeUserInputEvents);
        QApplication::restoreOverrideCursor();
        emit busy(QString());
    }
    return watcher.result();
}

bool FileOpener::acceptsDrag(const QMimeData* m) {
    // Files are opened; text and web links are accepted too, so that the drop can say why they
    // cannot be.
    return m->hasUrls() || m->hasText();
}

void FileOpener::drop(QDropEvent* e) {
    QStringList files, others;
    for (const auto& u : e->mimeData()->urls()) {
        if (u.isLocalFile())
            files << u.toLocalFile();
        else
            others << u.toDisplayString();
    }
    if (!e->mimeData()->hasUrls() && e->mimeData()->hasText()) {
        QString t = e->mimeData()->text().simplified();
        if (t.size() > 120) t = t.left(120) + QChar(0x2026);
        others << tr("text \"%1\"").arg(t);
    }
    if (files.isEmpty() && others.isEmpty()) return;
    e->acceptProposedAction();
    QMetaObject::invokeMethod(
        this,
        [this, files, others] {
            if (!others.isEmpty()) {
                const QString msg = tr("Only local files can be dropped here; not a file: %1.\n%2")
                                        .arg(others.join(QStringLiteral(", ")), openableKinds());
                for (int i = 0; i < others.size(); ++i)
                    emit refused(others[i], msg, tr("Cannot open a drop that is not a local file"),
                                 i == others.size() - 1);
            }
            if (!files.isEmpty()) openFiles(files, true);
        },
        Qt::QueuedConnection);
}

}   // namespace gp::ui
