#pragma once
// The dialogs before an export starts: where to write it, at what size (images) and from
// which level (the denoised signal); and where File ▸ Save results writes its results files.
#include <QSize>
#include <QString>
#include <optional>

#include "session/dataset.hpp"

QT_BEGIN_NAMESPACE
class QWidget;
QT_END_NAMESPACE

namespace gp::ui {

struct ExportKind;

struct ExportRequest {
    QString path;
    QSize size;          // images
    int fromLevel = 0;   // the denoised signal
};

// Asks for an export of `kind` of `d` (ignored for the comparison exports); nullopt when the
// user cancelled a dialog. `persist`: the folder chosen is proposed next time.
std::optional<ExportRequest> askExport(QWidget* parent, const ExportKind& kind, const DatasetPtr& d,
                                       bool persist);

// Asks for the results file of `d` (which has a result): NAME[_AXIS].gyroprint.h5, or the
// common part of the names when several axes are saved. `confirmReplace`: asks before
// replacing the per-axis files that exist. nullopt when the user cancelled.
std::optional<QString> askResultsPath(QWidget* parent, const DatasetPtr& d, bool persist,
                                      bool confirmReplace);

// Width and height in pixels; false when cancelled.
bool askImageSize(QWidget* parent, QSize& size, const QString& title);

}   // namespace gp::ui
