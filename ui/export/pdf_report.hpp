#pragma once
// PDF reports (QPdfWriter, A4 portrait, vector text and tables, embedded raster images of the
// 3D fingerprint and the charts). A report paints its pages on a logical A4 page of
// 2100 x 2970 units (0.1 mm), so the same code renders the PDF and PNG previews.
#include <QImage>
#include <QSize>
#include <QString>
#include <functional>

#include "session/analysis_settings.hpp"
#include "session/dataset.hpp"

class QPainter;

namespace gp::ui {

using ImageSource = std::function<QImage(QSize)>;   // renders a view at a pixel size

class Report {
public:
    static constexpr double kPageW = 2100, kPageH = 2970;
    virtual ~Report() = default;
    virtual int pageCount() const = 0;
    virtual QString title() const = 0;
    virtual void paintPage(QPainter& p, int page) const = 0;   // logical page coordinates
    double imageScale = 1.2;   // image pixels per logical unit (1.2 ~ 300 dpi on A4)
};

// One dataset: page 1 dataset, settings, fingerprint, ADEV chart with the slope lines;
// page 2 the coefficient charts per level and the coefficient table in IEEE and SI units,
// the recommended denoising level highlighted.
class DatasetReport : public Report {
public:
    DatasetPtr dataset;
    ImageSource fingerprint, adev, coefficients;
    int pageCount() const override { return 2; }
    QString title() const override;
    void paintPage(QPainter& p, int page) const override;
};

// Two gyros: page 1 both gyros' facts, both fingerprints (one colour scale), the overlaid ADEV
// curves and the comparison table (level 0 and the selected level, ratio A/B); page 2 the
// difference surface and both coefficient tables in IEEE units.
class ComparisonReport : public Report {
public:
    DatasetPtr a, b;
    int level = -1;
    DisplayUnits units = DisplayUnits::Ieee;
    ImageSource fingerprintA, fingerprintB, difference, adev;
    int pageCount() const override { return 2; }
    QString title() const override;
    void paintPage(QPainter& p, int page) const override;
};

// Atomic (QSaveFile): "" or the reason.
QString writePdfReport(const Report& r, const QString& path);
// Page `page` (0-based) as an image `width` pixels wide (A4 aspect), white background.
QImage renderReportPage(const Report& r, int page, int width);

} // namespace gp::ui
