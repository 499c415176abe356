#pragma once
// PDF reports (QPdfWriter, A4 portrait, vector text and tables, embedded raster images of the
// 3D fingerprint and the charts). A report paints its pages on a logical A4 page of
// 2100 x 2970 units (0.1 mm), so the same code renders the PDF and PNG previews.
#include <QImage>
#include <QSize>
#include <QString>
#include <functional>
#include <vector>

#include "gyroprint/common/progress.hpp"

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
    // Every image source of the report, so an export can render them ahead (some only on the
    // GUI thread) and paint the pages on a worker from the finished images.
    virtual std::vector<ImageSource*> sources() = 0;
    double imageScale = 1.2;   // image pixels per logical unit (1.2 ~ 300 dpi on A4)
};

// One dataset: page 1 dataset, settings, fingerprint, ADEV chart with the term lines;
// page 2 the coefficient charts per level and the coefficient table in IEEE and SI units,
// the recommended denoising level highlighted.
class DatasetReport : public Report {
public:
    DatasetPtr dataset;
    ImageSource fingerprint, adev, coefficients;
    int pageCount() const override { return 2; }
    QString title() const override;
    void paintPage(QPainter& p, int page) const override;
    std::vector<ImageSource*> sources() override { return {&fingerprint, &adev, &coefficients}; }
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
    std::vector<ImageSource*> sources() override {
        return {&fingerprintA, &fingerprintB, &difference, &adev};
    }
};

// Atomic (QSaveFile): "" or the reason. `cancel` (may be null) is checked between pages and
// before the commit: a cancelled report leaves no file.
QString writePdfReport(const Report& r, const QString& path, const CancelToken* cancel = nullptr);
// The (source, pixel size) requests painting `r` makes, in order: a dry run whose images are null.
struct ImageRequest {
    int source;   // index into r.sources()
    QSize size;
};
std::vector<ImageRequest> imageRequests(Report& r);
// Page `page` (0-based) as an image `width` pixels wide (A4 aspect), white background.
QImage renderReportPage(const Report& r, int page, int width);

}   // namespace gp::ui
