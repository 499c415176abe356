#pragma once
// Every export of the GUI as one table: each kind with the name the user is told, the file
// name and save-dialog filter it suggests, the image size it proposes, and the builder that
// turns what the window shows into an ExportJob (export_job.hpp). The Export menu's dialogs,
// MainWindow::startExport / exportNow and the headless --export all go through it.
#include <QFont>
#include <QSize>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <vector>

#include "export/export_job.hpp"
#include "main/panels.hpp"
#include "session/analysis_settings.hpp"
#include "session/dataset.hpp"

namespace gp::ui {

class PanelRenderer;
class SelectionModel;

// What the builders read: the panels as they are shown, the datasets and the selection.
struct ExportContext {
    Panels panels;
    DatasetModel* model = nullptr;
    const SelectionModel* selection = nullptr;
    PanelRenderer* renderer = nullptr;               // print style and report pages
    QFont font;                                      // the one-page report's text
    std::function<void(const QString&)> addRecent;   // results files saved (optional)

    DatasetPtr current() const;   // the dataset shown
    DisplayUnits units() const;
};

// One export being built: what its builder adds steps to and reads from.
struct ExportBuild {
    const ExportContext& ctx;
    const std::shared_ptr<ExportJob>& job;
    QString path;         // the target
    QString out;          // what the steps write (the staging file of one-file exports)
    QSize size;           // images
    int fromLevel = 0;    // denoised signal
    DatasetPtr dataset;   // the dataset shown when the export started
    std::shared_ptr<Dataset> snapshot;   // its copy for worker steps (ExportKind::readsDataset)
    // "" while the panels still show what the export started from; GUI steps check it first.
    std::function<QString()> unchanged;
};

struct ExportKind {
    const char* kind;       // startExport / exportNow key
    const char* label;      // what the user is told it is, untranslated ("fingerprint PNG")
    const char* fileName;   // the file the save dialog suggests; %1 = the recording's base name
    const char* filter;     // the save dialog's filter, untranslated
    QSize size;             // images: the size the dialog proposes; invalid = not an image
    // What must be there to start: a result of the dataset shown, also its fingerprint
    // surface, or the compare tab's two analysed datasets.
    enum class Needs { Result, Surface, Pair };
    Needs needs;
    bool readsDataset;   // worker steps read the dataset: the build gets a snapshot
    // Adds the steps to b.job: "" or the reason the export cannot be made.
    QString (*build)(ExportBuild& b);

    QString name() const;           // label, translated
    QString dialogFilter() const;   // filter, translated
    bool image() const { return size.isValid(); }
    bool comparison() const { return needs == Needs::Pair; }
};

const std::vector<ExportKind>& exportTable();
const ExportKind* findExport(const QString& kind);   // nullptr for an unknown kind
QStringList exportKinds();                           // in table order

// The export of `kind` to `path` as a job ready to run, or nullptr and *error.
std::shared_ptr<ExportJob> buildExport(const ExportContext& ctx, const QString& kind,
                                       const QString& path, QSize size, int fromLevel,
                                       QString* error);

// The results files saving `d` to `path` writes: one per analysed axis (axisSessionPath) when
// several axes of a recording are analysed, else `path` itself; none without a result.
QStringList resultsPaths(const DatasetPtr& d, const QString& path);

}   // namespace gp::ui
