#include "export/export_registry.hpp"

#include <QFileInfo>
#include <QRegularExpression>

#include "charts/adev_chart.hpp"
#include "charts/coefficient_charts.hpp"
#include "charts/imf_viewer.hpp"
#include "charts/noise_share_chart.hpp"
#include "export/exporters.hpp"
#include "export/kalibr.hpp"
#include "export/pdf_report.hpp"
#include "export/report_page.hpp"
#include "main/compare_view.hpp"
#include "main/fingerprint_pane.hpp"
#include "main/panel_renderer.hpp"
#include "main/selection_model.hpp"
#include "session/session_file.hpp"
#include "widgets/settings_panel.hpp"

namespace gp::ui {

using W = ExportJob::Where;

DatasetPtr ExportContext::current() const { return model->byId(selection->dataset()); }
DisplayUnits ExportContext::units() const { return panels.settings->settings().display; }

QString ExportKind::name() const { return QObject::tr(label); }
QString ExportKind::dialogFilter() const { return QObject::tr(filter); }

QStringList resultsPaths(const DatasetPtr& d, const QString& path) {
    if (!d || !d->result) return {};
    QStringList out;
    if (d->recording.channels.size() > 1 && d->analysedAxes() > 1 && !d->from_session) {
        for (int a = 0; a < int(d->recording.channels.size()); ++a)
            if (d->axisAnalysed(a))
                out << axisSessionPath(path, QString::fromStdString(d->recording.channels[a].name));
    } else {
        out << path;
    }
    return out;
}

namespace {

// ---------------------------------------------------------------- images

QString writeImageStep(ExportBuild& b, const std::shared_ptr<QImage>& image) {
    b.job->add(W::Worker, QObject::tr("writing PNG"),
               [image, out = b.out](const CancelToken& c) { return writePng(*image, out, &c); });
    return {};
}

QString buildFingerprint(ExportBuild& b) {
    auto image = std::make_shared<QImage>();
    FingerprintPane* fp = b.ctx.panels.fingerprint;
    const QSize size = b.size;
    if (auto render = fp->detachedRenderer()) {
        b.job->add(W::Worker, QObject::tr("rendering the 3D view"),
                   [image, render, size](const CancelToken&) {
                       *image = render(size);
                       return QString();
                   });
        // Offscreen GL can fail on some drivers (blank image): the widget's framebuffer then.
        b.job->add(W::Gui, QObject::tr("checking the image"),
                   [fp, image, size, unchanged = b.unchanged](const CancelToken&) {
                       if (imageVariance(*image) >= 1e-6) return QString();
                       if (auto e = unchanged(); !e.isEmpty()) return e;
                       *image = fp->renderImage(size);
                       return QString();
                   });
    } else {
        b.job->add(W::Gui, QObject::tr("rendering the fingerprint"),
                   [fp, image, size](const CancelToken&) {
                       *image = fp->renderImage(size);
                       return QString();
                   });
    }
    return writeImageStep(b, image);
}

// A chart rendered on the GUI thread in the print style, written on the worker.
using ChartRender = QImage (*)(const Panels&, QSize);
QString chartPng(ExportBuild& b, ChartRender chart) {
    auto image = std::make_shared<QImage>();
    b.job->add(W::Gui, QObject::tr("rendering the chart"),
               [chart, panels = b.ctx.panels, renderer = b.ctx.renderer, image, size = b.size,
                unchanged = b.unchanged](const CancelToken&) {
                   if (auto e = unchanged(); !e.isEmpty()) return e;
                   renderer->printStyled([&] { *image = chart(panels, size); });
                   return QString();
               });
    return writeImageStep(b, image);
}

QString buildAdev(ExportBuild& b) {
    return chartPng(b, [](const Panels& p, QSize s) { return p.adev->renderImage(s); });
}
QString buildCoefficientCharts(ExportBuild& b) {
    return chartPng(b, [](const Panels& p, QSize s) { return p.coeffs->renderImage(s); });
}
QString buildImfChart(ExportBuild& b) {
    return chartPng(b, [](const Panels& p, QSize s) { return p.imf->renderImage(s); });
}
QString buildShareChart(ExportBuild& b) {
    return chartPng(b, [](const Panels& p, QSize s) { return p.share->renderImage(s); });
}
QString buildCompareChart(ExportBuild& b) {
    return chartPng(b, [](const Panels& p, QSize s) { return p.compare->adev()->renderImage(s); });
}

QString buildReportPng(ExportBuild& b) {
    const QSize size = b.size.isValid() && !b.size.isEmpty() ? b.size : QSize(2000, 1414);
    const QSize fpSize = reportFingerprintSize(size);
    auto fp = std::make_shared<QImage>();
    auto image = std::make_shared<QImage>();
    if (auto render = b.ctx.panels.fingerprint->detachedRenderer())
        b.job->add(W::Worker, QObject::tr("rendering the 3D view"),
                   [fp, render, fpSize](const CancelToken&) {
                       *fp = render(fpSize);
                       return QString();
                   });
    b.job->add(W::Gui, QObject::tr("composing the page"),
               [ctx = b.ctx, fp, image, size, unchanged = b.unchanged](const CancelToken&) {
                   if (auto e = unchanged(); !e.isEmpty()) return e;
                   ctx.renderer->printStyled([&] {
                       *image = composeReportPage(ctx.current(), ctx.units(), size, ctx.font,
                                                  ctx.panels.fingerprint, ctx.panels.adev,
                                                  fp->isNull() ? nullptr : fp.get());
                   });
                   return QString();
               });
    return writeImageStep(b, image);
}

// ---------------------------------------------------------------- data files

QString textFile(ExportBuild& b, const QString& label,
                 std::function<QByteArray(const Dataset&)> make) {
    b.job->add(W::Worker, label,
               [out = b.out, snap = b.snapshot, make = std::move(make)](const CancelToken& c) {
                   return writeTextFile(out, make(*snap), &c);
               });
    return {};
}

QString buildAvCsv(ExportBuild& b) { return textFile(b, QObject::tr("writing CSV"), avMatrixCsv); }
QString buildCoefficientsCsv(ExportBuild& b) {
    return textFile(b, QObject::tr("writing CSV"), coefficientsCsv);
}
QString buildKalibr(ExportBuild& b) { return textFile(b, QObject::tr("writing YAML"), kalibrYaml); }

QString buildImfsCsv(ExportBuild& b) {
    b.job->add(W::Worker, QObject::tr("writing CSV"),
               [snap = b.snapshot, out = b.out](const CancelToken& c) {
                   return writeImfsCsv(*snap, out, &c);
               });
    return {};
}

QString buildDenoised(ExportBuild& b) {
    b.job->add(W::Worker, QObject::tr("writing"),
               [snap = b.snapshot, fromLevel = b.fromLevel, out = b.out](const CancelToken& c) {
                   return writeDenoised(*snap, fromLevel, out, &c);
               });
    return {};
}

QString buildResults(ExportBuild& b) {
    // One file per analysed axis (resultsPaths), each atomic: a cancel or a failure between
    // axes keeps the files already written, and says which.
    const auto& snap = b.snapshot;
    const QStringList paths = resultsPaths(b.dataset, b.path);
    std::vector<int> axes;
    if (paths.size() == 1)
        axes.push_back(-1);
    else
        for (int a = 0; a < int(snap->recording.channels.size()); ++a)
            if (snap->axisAnalysed(a)) axes.push_back(a);
    ExportJob* j = b.job.get();   // the steps are the job's: it outlives them
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const int axis = axes[i];
        const QString axisName =
            axis >= 0 ? QString::fromStdString(snap->recording.channels[std::size_t(axis)].name)
                      : QString();
        b.job->add(W::Worker,
                   axis >= 0 ? QObject::tr("saving axis %1").arg(axisName) : QObject::tr("saving"),
                   [snap, p = paths[int(i)], axis, axisName, j](const CancelToken& c) {
                       const QString err = saveSession(*snap, p, axis, &c);
                       if (err.isEmpty()) j->noteWritten(p);
                       return err.isEmpty() || axis < 0
                                  ? err
                                  : QObject::tr("%1 (axis %2): %3").arg(p, axisName, err);
                   });
    }
    b.job->add(W::Gui, QObject::tr("done"), [addRecent = b.ctx.addRecent, j](const CancelToken&) {
        if (addRecent)
            for (const auto& p : j->written()) addRecent(QFileInfo(p).absoluteFilePath());
        return QString();
    });
    b.job->summary = [j, path = b.path](ExportJob::Outcome o) {
        const QStringList written = j->written();
        const QStringList names = QStringList(written).replaceInStrings(
            QRegularExpression(QStringLiteral("^.*/")), QString());
        if (o == ExportJob::Outcome::Done)
            return written.size() > 1
                       ? QObject::tr("Saved %1 axes: %2 (reopen them with File ▸ Open)")
                             .arg(written.size())
                             .arg(names.join(QStringLiteral(", ")))
                       : QObject::tr("Saved %1 (reopen it with File ▸ Open)").arg(path);
        const QString what = o == ExportJob::Outcome::Cancelled ? QObject::tr("Save cancelled")
                                                                : QObject::tr("Save failed");
        return names.isEmpty()
                   ? QObject::tr("%1: nothing was written").arg(what)
                   : QObject::tr("%1 after writing %2").arg(what, names.join(QStringLiteral(", ")));
    };
    return {};
}

// ---------------------------------------------------------------- PDF reports

// A report whose images were rendered ahead: the sources look the finished images up (by source
// and size, in the order the dry run asked for them), so the pages can be painted on a worker.
void useRendered(Report& r, const std::vector<ImageRequest>& requests,
                 const std::shared_ptr<std::vector<QImage>>& images) {
    const auto sources = r.sources();
    for (std::size_t i = 0; i < sources.size(); ++i) {
        if (!*sources[i]) continue;
        *sources[i] = [requests, images, i](QSize size) {
            for (std::size_t k = 0; k < requests.size(); ++k)
                if (requests[k].source == int(i) && requests[k].size == size) return (*images)[k];
            return QImage();
        };
    }
}

// A dry run finds every image the pages ask for; each is rendered where it can be (3D views on
// the worker, charts on the GUI thread, one step each), then the worker paints and writes the
// PDF from those images. `detached`, per source: it renders on the worker.
QString pdfSteps(ExportBuild& b, const std::shared_ptr<Report>& report,
                 const std::vector<bool>& detached) {
    const auto requests = imageRequests(*report);
    auto images = std::make_shared<std::vector<QImage>>(requests.size());
    const auto sources = report->sources();
    for (std::size_t k = 0; k < requests.size(); ++k) {
        const ImageRequest rq = requests[k];
        const ImageSource src = *sources[std::size_t(rq.source)];
        if (detached[std::size_t(rq.source)]) {
            b.job->add(W::Worker, QObject::tr("rendering a 3D view"),
                       [src, rq, images, k](const CancelToken&) {
                           (*images)[k] = src(rq.size);
                           return QString();
                       });
        } else {
            b.job->add(W::Gui, QObject::tr("rendering a chart"),
                       [renderer = b.ctx.renderer, src, rq, images, k,
                        unchanged = b.unchanged](const CancelToken&) {
                           if (auto e = unchanged(); !e.isEmpty()) return e;
                           renderer->printStyled([&] { (*images)[k] = src(rq.size); });
                           return QString();
                       });
        }
    }
    useRendered(*report, requests, images);
    b.job->add(W::Worker, QObject::tr("writing PDF"), [report, out = b.out](const CancelToken& c) {
        return writePdfReport(*report, out, &c);
    });
    return {};
}

QString buildPdf(ExportBuild& b) {
    const Panels& p = b.ctx.panels;
    std::shared_ptr<DatasetReport> r = datasetReport(b.dataset, p.fingerprint, p.adev, p.coeffs);
    r->dataset = b.snapshot;
    auto render = p.fingerprint->detachedRenderer();   // one snapshot of the view
    if (render) r->fingerprint = render;
    return pdfSteps(b, r, {bool(render), false, false});
}

QString buildComparisonPdf(ExportBuild& b) {
    CompareView* c = b.ctx.panels.compare;
    std::shared_ptr<ComparisonReport> r =
        comparisonReport(c, b.ctx.model, b.ctx.units(), b.ctx.selection->level());
    if (!r->a || !r->b)
        return QObject::tr("the comparison needs two analysed datasets (Compare tab)");
    r->a = std::make_shared<Dataset>(*r->a);
    r->b = std::make_shared<Dataset>(*r->b);
    const FingerprintPane* panes[3] = {c->paneA(), c->paneB(), c->paneDiff()};
    ImageSource* targets[3] = {&r->fingerprintA, &r->fingerprintB, &r->difference};
    std::vector<bool> detached;
    for (int i = 0; i < 3; ++i) {
        auto render = panes[i]->detachedRenderer();
        if (render) *targets[i] = render;
        detached.push_back(bool(render));
    }
    detached.push_back(false);
    return pdfSteps(b, r, detached);
}

using N = ExportKind::Needs;
const QSize kChart(1600, 1000);
const char* const kPng = QT_TR_NOOP("PNG image (*.png)");
const char* const kCsv = QT_TR_NOOP("CSV (*.csv)");

}   // namespace

const std::vector<ExportKind>& exportTable() {
    static const std::vector<ExportKind> table{
        {"fingerprint", QT_TR_NOOP("fingerprint PNG"), "%1_fingerprint.png", kPng,
         QSize(1920, 1200), N::Surface, false, buildFingerprint},
        {"adev", QT_TR_NOOP("Allan deviation chart PNG"), "%1_adev.png", kPng, kChart, N::Result,
         false, buildAdev},
        {"coefficients-png", QT_TR_NOOP("coefficient charts PNG"), "%1_coefficients.png", kPng,
         kChart, N::Result, false, buildCoefficientCharts},
        {"imf-png", QT_TR_NOOP("IMF chart PNG"), "%1_imf.png", kPng, kChart, N::Result, false,
         buildImfChart},
        {"share-png", QT_TR_NOOP("noise share chart PNG"), "%1_share.png", kPng, kChart, N::Result,
         false, buildShareChart},
        {"compare-png", QT_TR_NOOP("comparison chart PNG"), "%1_compare.png", kPng, kChart, N::Pair,
         false, buildCompareChart},
        {"av", QT_TR_NOOP("AV matrix CSV"), "%1_av.csv", kCsv, {}, N::Result, true, buildAvCsv},
        {"coefficients",
         QT_TR_NOOP("coefficients CSV"),
         "%1_coefficients.csv",
         kCsv,
         {},
         N::Result,
         true,
         buildCoefficientsCsv},
        {"imfs", QT_TR_NOOP("IMFs CSV"), "%1_imfs.csv", kCsv, {}, N::Result, true, buildImfsCsv},
        {"denoised",
         QT_TR_NOOP("denoised signal"),
         "%1_denoised.csv",
         QT_TR_NOOP("CSV (*.csv);;HDF5 (*.h5)"),
         {},
         N::Result,
         true,
         buildDenoised},
        {"report", QT_TR_NOOP("report PNG"), "%1_report.png", kPng, QSize(2000, 1414), N::Result,
         false, buildReportPng},
        {"kalibr",
         QT_TR_NOOP("Kalibr imu.yaml"),
         "imu.yaml",
         QT_TR_NOOP("YAML (*.yaml *.yml)"),
         {},
         N::Result,
         true,
         buildKalibr},
        {"pdf",
         QT_TR_NOOP("PDF report"),
         "%1_report.pdf",
         QT_TR_NOOP("PDF (*.pdf)"),
         {},
         N::Result,
         true,
         buildPdf},
        {"compare-pdf",
         QT_TR_NOOP("comparison PDF report"),
         "%1_compare.pdf",
         QT_TR_NOOP("PDF (*.pdf)"),
         {},
         N::Pair,
         false,
         buildComparisonPdf},
        {"results",
         QT_TR_NOOP("results file"),
         "%1.gyroprint.h5",
         QT_TR_NOOP("Gyroprint results (*.gyroprint.h5)"),
         {},
         N::Result,
         true,
         buildResults},
    };
    return table;
}

const ExportKind* findExport(const QString& kind) {
    for (const auto& k : exportTable())
        if (kind == QLatin1String(k.kind)) return &k;
    return nullptr;
}

QStringList exportKinds() {
    QStringList out;
    for (const auto& k : exportTable()) out << QLatin1String(k.kind);
    return out;
}

std::shared_ptr<ExportJob> buildExport(const ExportContext& ctx, const QString& kind,
                                       const QString& path, QSize size, int fromLevel,
                                       QString* error) {
    auto fail = [error](const QString& e) {
        *error = e;
        return std::shared_ptr<ExportJob>();
    };
    const ExportKind* k = findExport(kind);
    if (!k) return fail(QObject::tr("unknown export \"%1\"").arg(kind));
    auto job = std::make_shared<ExportJob>(k->name(), path);
    // One-file exports write a staging file that the job renames to `path` when all went well
    // (results: one file per axis, each written atomically by the core).
    const bool results = kind == QLatin1String("results");
    const QString out = results ? path : job->staged();
    const DatasetPtr d = ctx.current();
    CompareView* compare = ctx.panels.compare;
    if (k->needs == ExportKind::Needs::Pair && !compare->ready())
        return fail(QObject::tr("the comparison needs two analysed datasets (Compare tab)"));
    if (k->needs == ExportKind::Needs::Surface && !ctx.panels.fingerprint->hasSurface())
        return fail(QObject::tr("no fingerprint to export: run an analysis first"));
    if (k->needs != ExportKind::Needs::Pair && !(d && d->result))
        return fail(QObject::tr("no analysis result to export: run the analysis first"));
    // Workers read a copy, so a rerun or a closed dataset cannot change what they write; the GUI
    // steps render widgets, which must still show what the export started from. Only the
    // exports whose workers read the dataset copy it (the recording's samples included).
    const auto snap = d && k->readsDataset ? std::make_shared<Dataset>(*d) : nullptr;
    const std::shared_ptr<const EmdavResult> shownResult = d ? d->result : nullptr;
    const auto shownPair = compare->pair();
    auto unchanged = [compare, model = ctx.model, selection = ctx.selection,
                      comparison = k->comparison(), id = d ? d->id : -1, shownResult,
                      shownPair]() -> QString {
        if (comparison)
            return compare->ready() && compare->pair() == shownPair
                       ? QString()
                       : QObject::tr("the comparison changed during the export; export again");
        const auto c = model->byId(selection->dataset());
        return c && c->id == id && c->result == shownResult
                   ? QString()
                   : QObject::tr("the dataset shown changed during the export; export again");
    };
    ExportBuild b{ctx, job, path, out, size, fromLevel, d, snap, unchanged};
    if (auto e = k->build(b); !e.isEmpty()) return fail(e);
    return job;
}

}   // namespace gp::ui
