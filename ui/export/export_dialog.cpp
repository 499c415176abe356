#include "export/export_dialog.hpp"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QMessageBox>
#include <QSettings>
#include <QSpinBox>

#include "export/export_registry.hpp"

namespace gp::ui {

namespace {
QString exportDir() {
    return QSettings().value(QStringLiteral("export/dir"), QDir::homePath()).toString();
}
void rememberDir(bool persist, const QString& path) {
    if (persist) QSettings().setValue(QStringLiteral("export/dir"), QFileInfo(path).absolutePath());
}
}   // namespace

bool askImageSize(QWidget* parent, QSize& size, const QString& title) {
    QDialog dlg(parent);
    dlg.setWindowTitle(title);
    auto* form = new QFormLayout(&dlg);
    auto* w = new QSpinBox(&dlg);
    auto* h = new QSpinBox(&dlg);
    for (auto* s : {w, h}) {
        s->setRange(64, 16384);
        s->setSuffix(QStringLiteral(" px"));
    }
    w->setValue(size.width());
    h->setValue(size.height());
    form->addRow(QObject::tr("Width:"), w);
    form->addRow(QObject::tr("Height:"), h);
    auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    QObject::connect(bb, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    QObject::connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    form->addRow(bb);
    if (dlg.exec() != QDialog::Accepted) return false;
    size = QSize(w->value(), h->value());
    return true;
}

std::optional<ExportRequest> askExport(QWidget* parent, const ExportKind& kind, const DatasetPtr& d,
                                       bool persist) {
    const bool comparison = kind.comparison();
    const QString base =
        d && !comparison ? QFileInfo(d->path).completeBaseName() : QStringLiteral("comparison");
    QString name = QLatin1String(kind.fileName);
    if (name.contains(QLatin1String("%1"))) name = name.arg(base);
    const QString suggested = exportDir() + QLatin1Char('/') + name;
    ExportRequest req;
    req.size = kind.size;
    if (QLatin1String(kind.kind) == QLatin1String("denoised") && d && d->result) {
        bool ok = false;
        req.fromLevel = QInputDialog::getInt(
            parent, QObject::tr("Denoised signal"),
            QObject::tr("Sum the levels from this level on (recommended: %1).\nLevel 0 keeps the "
                        "original signal.")
                .arg(d->result->recommended_level),
            d->result->recommended_level, 0, int(d->result->levels.size()), 1, &ok);
        if (!ok) return std::nullopt;
    }
    if (kind.image() && !askImageSize(parent, req.size, QObject::tr("Image size")))
        return std::nullopt;
    req.path =
        QFileDialog::getSaveFileName(parent, QObject::tr("Export"), suggested, kind.dialogFilter());
    if (req.path.isEmpty()) return std::nullopt;
    rememberDir(persist, req.path);
    return req;
}

std::optional<QString> askResultsPath(QWidget* parent, const DatasetPtr& d, bool persist,
                                      bool confirmReplace) {
    QString base = QFileInfo(d->path).fileName();
    for (const char* suf :
         {".gyroprint.h5", ".h5", ".hdf5", ".csv", ".txt", ".tsv", ".dat", ".db3", ".mcap"})
        if (base.endsWith(QLatin1String(suf), Qt::CaseInsensitive)) {
            base.chop(int(qstrlen(suf)));
            break;
        }
    // Several analysed axes: one file per axis, NAME_AXIS.gyroprint.h5 (the name asked for is
    // the common part); one axis: that axis' file.
    const int axis = d->analysed_axis;
    const bool several = resultsPaths(d, QStringLiteral("x.gyroprint.h5")).size() > 1;
    if (d->recording.channels.size() > 1 && axis >= 0 && !d->from_session && !several)
        base += QLatin1Char('_') + QString::fromStdString(d->recording.channels[axis].name);
    const ExportKind* results = findExport(QStringLiteral("results"));
    QString path = QFileDialog::getSaveFileName(
        parent,
        several ? QObject::tr("Save results of every analysed axis") : QObject::tr("Save results"),
        exportDir() + QLatin1Char('/') + base + QStringLiteral(".gyroprint.h5"),
        results->dialogFilter());
    if (path.isEmpty()) return std::nullopt;
    if (!path.endsWith(QLatin1String(".h5"), Qt::CaseInsensitive))
        path += QStringLiteral(".gyroprint.h5");
    rememberDir(persist, path);
    QStringList existing;
    for (const auto& p : resultsPaths(d, path))
        if (p != path && QFileInfo::exists(p)) existing << QFileInfo(p).fileName();
    if (!existing.isEmpty() && confirmReplace &&
        QMessageBox::question(
            parent, QObject::tr("Save results"),
            QObject::tr("Replace %1?").arg(existing.join(QStringLiteral(", ")))) !=
            QMessageBox::Yes)
        return std::nullopt;
    return path;
}

}   // namespace gp::ui
