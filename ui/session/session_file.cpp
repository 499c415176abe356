#include "session/session_file.hpp"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/build_info.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "widgets/import_dialog.hpp"

namespace gp::ui {

bool isResultsFile(const QString& path, const Progress* progress) {
    if (!isHdf5File(path)) return false;
    try {
        auto kind = read_hdf5_string_attribute(path.toStdString(), "/gyroprint", "kind", progress);
        return kind && *kind == "results";
    } catch (const Cancelled&) { throw; } catch (const HangError&) {
        throw;   // reading it again as a recording would wait for the helper's timeout a second time
    } catch (...) { return false; }
}

QString settingsToJson(const AnalysisSettings& s) {
    ResultsSettings rs;
    rs.analysis = s.emdav;
    rs.description = s.describe().toStdString();
    rs.written_by = "gyroprint " + std::string(version());
    return QString::fromStdString(results_settings_json(rs));
}

// The GUI-only JSON of files saved before the shared schema existed.
static bool legacyGuiSettings(const QJsonObject& o, AnalysisSettings& s) {
    if (o.value(QStringLiteral("format")).toString() != QLatin1String("gyroprint-gui-settings/1"))
        return false;
    AnalysisSettings r;
    EmdavSettings& e = r.emdav;
    const int est = o.value(QStringLiteral("estimator_id")).toInt(int(e.estimator));
    if (est >= 0 && est <= int(Estimator::Totdev)) e.estimator = Estimator(est);
    const QString grid = o.value(QStringLiteral("tau_grid")).toString();
    try {
        // "10/decade" was the GUI's own spelling of per-decade:10.
        if (grid.endsWith(QLatin1String("/decade")))
            e.taus =
                parse_tau_grid("per-decade:" + grid.section(QLatin1Char('/'), 0, 0).toStdString());
        else if (!grid.isEmpty())
            e.taus = parse_tau_grid(grid.toStdString());
    } catch (const std::exception&) { return false; }
    const int m = o.value(QStringLiteral("emd_method_id")).toInt(int(e.method));
    if (m >= 0 && m <= int(EmdMethod::Ceemdan)) e.method = EmdMethod(m);
    // Those files numbered the rules SD + IMF condition = 0, SD = 1, S-number, fixed, Rilling.
    const int rule = o.value(QStringLiteral("stop_rule_id")).toInt(-1);
    constexpr StopRule kLegacyRules[] = {StopRule::SdWithImfCondition, StopRule::Sd,
                                         StopRule::SNumber, StopRule::FixedSifts,
                                         StopRule::Rilling};
    if (rule >= 0 && rule < 5) e.emd.rule = kLegacyRules[rule];
    e.emd.sd_threshold = o.value(QStringLiteral("sd_threshold")).toDouble(e.emd.sd_threshold);
    e.emd.max_imfs = o.value(QStringLiteral("max_imfs")).toInt(e.emd.max_imfs);
    e.ensemble.trials = o.value(QStringLiteral("ensemble_trials")).toInt(e.ensemble.trials);
    e.noise_method =
        o.value(QStringLiteral("coefficient_method")).toString() == QLatin1String("slope")
            ? NoiseMethod::Slope
            : NoiseMethod::Fit;
    r.display = s.display;
    s = r;
    return true;
}

bool settingsFromJson(const QString& json, AnalysisSettings& s) {
    try {
        if (auto rs = parse_results_settings_json(json.toStdString(), "settings")) {
            const DisplayUnits display = s.display;   // a view preference, not part of the analysis
            s.emdav = rs->analysis;
            s.emdav.keep_imfs = true;
            s.display = display;
            return true;
        }
    } catch (const InputError&) { return false; }
    QJsonParseError err{};
    const auto doc = QJsonDocument::fromJson(json.toUtf8(), &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject()) return false;
    return legacyGuiSettings(doc.object(), s);
}

QString saveSession(const Dataset& d, const QString& path, int axis, const CancelToken* cancel) {
    const EmdavResult* result = d.result.get();
    const AnalysisSettings* settings = &d.analysed_with;
    if (axis < 0) {
        axis = d.analysed_axis >= 0 ? d.analysed_axis : d.axis;
    } else if (d.axisAnalysed(axis)) {
        result = d.axis_results[axis].get();
        settings = &d.axis_settings[axis];
    } else {
        result = nullptr;
    }
    if (!result) return QObject::tr("no analysis result to save: run the analysis first");
    ResultsProvenance p;
    p.source =
        (d.from_session && !d.recording.source.empty()) ? d.recording.source : d.path.toStdString();
    p.label = d.recording.label;
    p.channel =
        axis >= 0 && axis < int(d.recording.channels.size()) ? d.recording.channels[axis].name : "";
    p.settings_json = settingsToJson(*settings).toStdString();
    try {
        Progress progress;
        progress.cancel = cancel;
        write_emdav_results(path.toStdString(), *result, p, &progress);
    } catch (const std::exception& e) { return QString::fromUtf8(e.what()); }
    return {};
}

QString axisSessionPath(const QString& path, const QString& axisName) {
    QString base = path;
    for (const char* suf : {".gyroprint.h5", ".h5", ".hdf5"})
        if (base.endsWith(QLatin1String(suf), Qt::CaseInsensitive)) {
            base.chop(int(qstrlen(suf)));
            break;
        }
    QString name = axisName;
    for (QChar& c : name)
        if (!c.isLetterOrNumber() && c != QLatin1Char('-') && c != QLatin1Char('.'))
            c = QLatin1Char('_');
    return base + QLatin1Char('_') + name + QStringLiteral(".gyroprint.h5");
}

LoadedSession loadSession(const QString& path, const Progress* progress) {
    SavedResults saved = read_emdav_results(path.toStdString(), progress);
    LoadedSession out;
    const EmdavResult& r = saved.result;
    if (r.levels.empty()) throw InputError(path.toStdString(), "the results file holds no levels");
    Recording& rec = out.recording;
    rec.source = saved.provenance.source;
    rec.label = saved.provenance.label.empty() ? QFileInfo(path).completeBaseName().toStdString()
                                               : saved.provenance.label;
    rec.sample_rate_hz = r.sample_rate_hz;
    Channel ch;
    ch.name = saved.provenance.channel.empty() ? "rate" : saved.provenance.channel;
    ch.unit = r.unit;
    // The original signal is not stored; level 0 is exactly the sum of the IMFs and the residue.
    const auto& dec = r.decomposition;
    std::size_t n = dec.residue.size();
    for (const auto& imf : dec.imfs) n = std::max(n, imf.size());
    ch.samples.assign(n, 0.0);
    for (const auto& imf : dec.imfs)
        for (std::size_t i = 0; i < imf.size(); ++i) ch.samples[i] += imf[i];
    for (std::size_t i = 0; i < dec.residue.size(); ++i) ch.samples[i] += dec.residue[i];
    rec.channels.push_back(std::move(ch));
    out.settingsText = QString::fromStdString(saved.provenance.settings_json);
    AnalysisSettings s;
    if (saved.settings) {
        s.emdav = saved.settings->analysis;
        s.emdav.keep_imfs = true;
    } else if (!settingsFromJson(out.settingsText, s)) {
        out.settingsWarning =
            QObject::tr("%1 — the settings shown are the defaults, not the ones of this analysis")
                .arg(QString::fromStdString(saved.settings_problem));
    }
    out.settings = s;
    out.source = QString::fromStdString(saved.provenance.source);
    out.result = std::make_shared<const EmdavResult>(std::move(saved.result));
    return out;
}

}   // namespace gp::ui
