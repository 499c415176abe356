#include "main/panel_renderer.hpp"

#include <QLayout>
#include <QPainter>
#include <QWidget>
#include <algorithm>

#include "charts/adev_chart.hpp"
#include "charts/chart_style.hpp"
#include "charts/coefficient_charts.hpp"
#include "charts/imf_viewer.hpp"
#include "charts/noise_share_chart.hpp"
#include "export/pdf_report.hpp"
#include "export/report_page.hpp"
#include "main/compare_view.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/selection_model.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/settings_panel.hpp"

namespace gp::ui {

PanelRenderer::PanelRenderer(QWidget* window, const Panels& panels, DatasetModel* model,
                             SelectionModel* selection)
    : window_(window), panels_(panels), model_(model), selection_(selection) {}

DatasetPtr PanelRenderer::current() const { return model_->byId(selection_->dataset()); }

QImage PanelRenderer::renderWindow() {
    QImage img = window_->grab().toImage();
    QPainter p(&img);
    for (auto* pane : window_->findChildren<FingerprintPane*>()) {
        QWidget* gl = pane->glWidget();
        if (!gl || !gl->isVisible() || gl->width() < 2 || gl->height() < 2) continue;
        const QRect r(gl->mapTo(window_, QPoint(0, 0)), gl->size());
        const qreal dpr = img.devicePixelRatio();
        QImage sub = pane->renderImage(gl->size() * dpr);
        if (!sub.isNull()) p.drawImage(r, sub);
    }
    p.end();
    return img;
}

QStringList PanelRenderer::panelNames() {
    return {QStringLiteral("fingerprint"), QStringLiteral("adev"),   QStringLiteral("coefficients"),
            QStringLiteral("share"),       QStringLiteral("imfs"),   QStringLiteral("table"),
            QStringLiteral("difference"),  QStringLiteral("report"), QStringLiteral("report2")};
}

QImage PanelRenderer::renderPanel(const QString& name, QSize size, QString* error) {
    auto fail = [&](const QString& why) {
        if (error) *error = why;
        return QImage();
    };
    auto d = current();
    const bool diff = name == QLatin1String("difference");
    if (!diff && (!d || !d->result)) return fail(QObject::tr("no analysis result to show"));
    if (name == QLatin1String("fingerprint")) {
        if (!panels_.fingerprint->hasSurface()) return fail(QObject::tr("no fingerprint surface"));
        return panels_.fingerprint->renderImage(size);
    }
    if (diff) {
        const auto [ia, ib] = panels_.compare->pair();
        if (ia == ib || !panels_.compare->ready() || !panels_.compare->paneDiff()->hasSurface())
            return fail(QObject::tr(
                "the difference surface needs two analysed datasets (--demo or two files)"));
        return panels_.compare->paneDiff()->renderImage(size);
    }
    if (name == QLatin1String("adev")) return panels_.adev->renderImage(size);
    if (name == QLatin1String("coefficients")) return panels_.coeffs->renderImage(size);
    if (name == QLatin1String("share")) return panels_.share->renderImage(size);
    if (name == QLatin1String("imfs")) return panels_.imf->renderImage(size);
    if (name == QLatin1String("report") || name == QLatin1String("report2")) {
        // The A4 page as large as fits into the size, centred on white.
        const int pw = std::min(size.width(), int(size.height() * Report::kPageW / Report::kPageH));
        const QImage page = reportPreview(name == QLatin1String("report") ? 0 : 1, pw);
        if (page.isNull()) return fail(QObject::tr("the report could not be rendered"));
        QImage img(size, QImage::Format_ARGB32);
        img.fill(Qt::white);
        QPainter p(&img);
        p.drawImage(QPoint((size.width() - page.width()) / 2, (size.height() - page.height()) / 2),
                    page);
        p.setPen(QColor(190, 195, 205));
        p.drawRect(
            QRect(QPoint((size.width() - page.width()) / 2, (size.height() - page.height()) / 2),
                  page.size())
                .adjusted(0, 0, -1, -1));
        return img;
    }
    if (name == QLatin1String("table")) {
        // The table widget laid out at the requested size / 1.5, rendered at 1.5x (so the text is
        // as legible as the charts' at that size), then back in its dock.
        constexpr qreal zoom = 1.5;
        // The table and its notes (the dock's content).
        const QSize keep = panels_.tablePanel->size();
        const QSize logical(int(size.width() / zoom), int(size.height() / zoom));
        panels_.tablePanel->resize(logical);
        panels_.tablePanel->layout()->activate();
        panels_.table->resizeColumnsToContents();
        QImage img(size, QImage::Format_ARGB32);
        img.fill(panels_.table->palette().color(QPalette::Base));
        {
            QPainter p(&img);
            p.setRenderHint(QPainter::TextAntialiasing);
            p.scale(zoom, zoom);
            panels_.tablePanel->render(&p);
        }
        panels_.tablePanel->resize(keep);
        panels_.tablePanel->layout()->activate();
        return img;
    }
    return fail(QObject::tr("unknown panel '%1'").arg(name));
}

void PanelRenderer::rebuildCharts() {
    auto d = current();
    const DisplayUnits u = panels_.settings->settings().display;
    DatasetPtr r = d && d->result ? d : nullptr;
    panels_.adev->setTauLimits(panels_.settings->settings().emdav.tau_min_s,
                               panels_.settings->settings().emdav.tau_max_s);
    panels_.adev->setDataset(r, u);
    panels_.coeffs->setDataset(r, u);
    panels_.imf->setDataset(r, u);
    panels_.share->setDataset(r);
    panels_.compare->refresh();
    selection_->reannounceLevel();   // the rebuilt charts highlight the level again
}

void PanelRenderer::printStyled(const std::function<void()>& render) {
    if (!isDarkPalette()) {
        render();
        return;
    }
    {
        PrintStyle light;   // the charts are rebuilt light for the export ...
        rebuildCharts();
        render();
    }
    rebuildCharts();   // ... and dark again for the screen
}

QImage PanelRenderer::composeReport(QSize size) {
    QImage img;
    printStyled([&] {
        img = composeReportPage(current(), panels_.settings->settings().display, size,
                                window_->font(), panels_.fingerprint, panels_.adev);
    });
    return img;
}

QImage PanelRenderer::reportPreview(int page, int width, bool comparison) {
    QImage img;
    printStyled([&] { img = reportPage(page, width, comparison); });
    return img;
}

QImage PanelRenderer::reportPage(int page, int width, bool comparison) {
    if (comparison) {
        if (!panels_.compare->ready()) return {};
        return renderReportPage(
            *comparisonReport(panels_.compare, model_, panels_.settings->settings().display,
                              selection_->level()),
            page, width);
    }
    auto d = current();
    if (!d || !d->result) return {};
    return renderReportPage(*datasetReport(d, panels_.fingerprint, panels_.adev, panels_.coeffs),
                            page, width);
}

}   // namespace gp::ui
