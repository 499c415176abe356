#pragma once
// Report pages painted from the window's panels: the one-page report PNG (dataset facts, the
// fingerprint, the ADEV chart, the coefficient table) and the image sources of the PDF
// reports (pdf_report.hpp), which render the panels as they are shown.
#include <QFont>
#include <QImage>
#include <QSize>
#include <memory>

#include "export/pdf_report.hpp"
#include "session/analysis_settings.hpp"
#include "session/dataset.hpp"

namespace gp::ui {

class AdevChart;
class CoefficientCharts;
class CompareView;
class FingerprintPane;

// The size the 3D view takes on a one-page report of `page` pixels.
QSize reportFingerprintSize(QSize page);

// The one-page report of `d` at `size` pixels (a white page when `d` has no result), text in
// `font`. `fingerprint`: the 3D view already rendered at reportFingerprintSize(size); without
// it the page renders `fp` itself.
QImage composeReportPage(const DatasetPtr& d, DisplayUnits u, QSize size, const QFont& font,
                         FingerprintPane* fp, AdevChart* adev, const QImage* fingerprint = nullptr);

// The PDF report of one dataset, its images rendered from these panels.
std::unique_ptr<DatasetReport> datasetReport(const DatasetPtr& d, FingerprintPane* fp,
                                             AdevChart* adev, CoefficientCharts* coeffs);
// The comparison PDF report of the compare tab's two datasets at `level`.
std::unique_ptr<ComparisonReport> comparisonReport(CompareView* c, DatasetModel* model,
                                                   DisplayUnits u, int level);

}   // namespace gp::ui
