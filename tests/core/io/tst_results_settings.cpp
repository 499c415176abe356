// The analysis-settings JSON of results files (schema gyroprint-analysis-settings, version 1,
// docs/hdf5-layout.md): every setting survives a round trip exactly, the documented key names
// and spellings are what is written, older plain-text settings are recognised as such, and a
// malformed or newer document is rejected naming the key.
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

// Every field away from its default.
ResultsSettings unusual() {
    ResultsSettings r;
    EmdavSettings& s = r.analysis;
    s.method = EmdMethod::Ceemdan;
    s.estimator = Estimator::Mdev;
    s.taus = parse_tau_grid("1,2,4,10,100");
    s.noise_method = NoiseMethod::Slope;
    s.keep_imfs = false;
    s.emd.rule = StopRule::Rilling;
    s.emd.sd_threshold = 0.35;
    s.emd.s_number = 7;
    s.emd.fixed_sifts = 12;
    s.emd.rilling_theta1 = 0.04;
    s.emd.rilling_theta2 = 0.45;
    s.emd.rilling_alpha = 0.06;
    s.emd.max_sifts = 55;
    s.emd.max_imfs = 6;
    s.emd.spline = SplineKind::NotAKnot;
    s.emd.local_refinement = false;
    s.ensemble.trials = 17;
    s.ensemble.noise_amplitude = 0.15;
    s.ensemble.seed = 18446744073709551557ull;   // > 2^63: must stay exact
    r.description = "mdev, taus 1,2,4,10,100, Rilling";
    r.written_by = "gyroprint-cli 0.1.0";
    return r;
}

void compareSettings(const ResultsSettings& a, const ResultsSettings& b) {
    const EmdavSettings &x = a.analysis, &y = b.analysis;
    QVERIFY(x.method == y.method);
    QVERIFY(x.estimator == y.estimator);
    QVERIFY(x.taus.kind == y.taus.kind);
    QVERIFY(x.taus.explicit_m == y.taus.explicit_m);
    QCOMPARE(x.taus.per_decade, y.taus.per_decade);
    QVERIFY(x.noise_method == y.noise_method);
    QCOMPARE(x.keep_imfs, y.keep_imfs);
    QVERIFY(x.emd.rule == y.emd.rule);
    QCOMPARE(x.emd.sd_threshold, y.emd.sd_threshold);
    QCOMPARE(x.emd.s_number, y.emd.s_number);
    QCOMPARE(x.emd.fixed_sifts, y.emd.fixed_sifts);
    QCOMPARE(x.emd.rilling_theta1, y.emd.rilling_theta1);
    QCOMPARE(x.emd.rilling_theta2, y.emd.rilling_theta2);
    QCOMPARE(x.emd.rilling_alpha, y.emd.rilling_alpha);
    QCOMPARE(x.emd.max_sifts, y.emd.max_sifts);
    QCOMPARE(x.emd.max_imfs, y.emd.max_imfs);
    QVERIFY(x.emd.spline == y.emd.spline);
    QCOMPARE(x.emd.local_refinement, y.emd.local_refinement);
    QCOMPARE(x.ensemble.trials, y.ensemble.trials);
    QCOMPARE(x.ensemble.noise_amplitude, y.ensemble.noise_amplitude);
    QCOMPARE(x.ensemble.seed, y.ensemble.seed);
    QCOMPARE(a.description, b.description);
    QCOMPARE(a.written_by, b.written_by);
}

// The JSON of `unusual()` with one change applied.
std::string edited(void (*edit)(nlohmann::json&)) {
    auto j = nlohmann::json::parse(results_settings_json(unusual()));
    edit(j);
    return j.dump();
}

QString problem(const std::string& text) {
    try {
        parse_results_settings_json(text, "f.h5: /results@settings");
    } catch (const InputError& e) { return QString::fromStdString(e.what()); }
    return {};
}

}   // namespace

class TestResultsSettings : public QObject {
    Q_OBJECT
private slots:
    void roundTripIsExact() {
        const ResultsSettings in = unusual();
        const auto back = parse_results_settings_json(results_settings_json(in), "here");
        QVERIFY(back);
        compareSettings(in, *back);
        // The defaults too, and each tau grid form.
        for (const char* grid : {"octave", "decade", "all", "per-decade:10", "3"}) {
            ResultsSettings d;
            d.analysis.taus = parse_tau_grid(grid);
            const auto b = parse_results_settings_json(results_settings_json(d), "here");
            QVERIFY(b);
            compareSettings(d, *b);
            QCOMPARE(QString::fromStdString(nlohmann::json::parse(results_settings_json(d))
                                                .at("tau_grid")
                                                .get<std::string>()),
                     QString(grid));
        }
    }

    void documentedKeysAndSpellings() {
        const auto j = nlohmann::json::parse(results_settings_json(unusual()));
        QCOMPARE(j.at("schema").get<std::string>(), std::string("gyroprint-analysis-settings"));
        QCOMPARE(j.at("version").get<int>(), 1);
        QCOMPARE(j.at("estimator").get<std::string>(), std::string("mdev"));
        QCOMPARE(j.at("tau_grid").get<std::string>(), std::string("1,2,4,10,100"));
        QCOMPARE(j.at("coefficient_method").get<std::string>(), std::string("slope"));
        QCOMPARE(j.at("decomposition").get<std::string>(), std::string("ceemdan"));
        QCOMPARE(j.at("emd").at("stop_rule").get<std::string>(), std::string("rilling"));
        QCOMPARE(j.at("emd").at("spline").get<std::string>(), std::string("not-a-knot"));
        QCOMPARE(j.at("emd").at("max_sifts").get<int>(), 55);
        QCOMPARE(j.at("ensemble").at("seed").get<std::uint64_t>(), 18446744073709551557ull);
        QCOMPARE(j.at("keep_imfs").get<bool>(), false);
        QCOMPARE(j.at("written_by").get<std::string>(), std::string("gyroprint-cli 0.1.0"));
        // The stop rules by the CLI's --stop names.
        const std::pair<StopRule, const char*> rules[] = {
            {StopRule::SdWithImfCondition, "sd-imf"}, {StopRule::Sd, "sd"},
            {StopRule::SNumber, "s-number"},          {StopRule::FixedSifts, "fixed"},
            {StopRule::Rilling, "rilling"},           {StopRule::FixedThenImf, "fixed-imf"}};
        for (const auto& [rule, name] : rules) {
            ResultsSettings r;
            r.analysis.emd.rule = rule;
            const std::string text = results_settings_json(r);
            QCOMPARE(nlohmann::json::parse(text).at("emd").at("stop_rule").get<std::string>(),
                     std::string(name));
            const auto back = parse_results_settings_json(text, "f");
            QVERIFY(back);
            QVERIFY(back->analysis.emd.rule == rule);
        }
        // The default rule is written under its own name.
        QCOMPARE(nlohmann::json::parse(results_settings_json(ResultsSettings{}))
                     .at("emd")
                     .at("stop_rule")
                     .get<std::string>(),
                 std::string("fixed-imf"));
    }

    void olderRuleNamesStillRead() {
        // Files written while sd-imf was the default name it explicitly; they keep reading as that
        // rule (not as today's default), whatever the default is now.
        const std::string old =
            R"({"schema":"gyroprint-analysis-settings","version":1,"written_by":"gyroprint-cli 0.1.0",)"
            R"("estimator":"oadev","tau_grid":"octave","coefficient_method":"fit","decomposition":"emd",)"
            R"("emd":{"stop_rule":"sd-imf","sd_threshold":0.2,"s_number":4,"fixed_sifts":10,"rilling_theta1":0.05,)"
            R"("rilling_theta2":0.5,"rilling_alpha":0.05,"max_sifts":100,"max_imfs":0,"spline":"natural",)"
            R"("local_refinement":true},"ensemble":{"trials":50,"noise_amplitude":0.2,"seed":12345},"keep_imfs":true,)"
            R"("description":"oadev, taus octave, SD<0.2 + IMF condition"})";
        const auto r = parse_results_settings_json(old, "old.h5");
        QVERIFY(r);
        QVERIFY(r->analysis.emd.rule == StopRule::SdWithImfCondition);
        QCOMPARE(r->analysis.emd.sd_threshold, 0.2);
        QVERIFY(r->analysis.emd.local_refinement);
        for (const char* name : {"sd", "s-number", "fixed", "rilling"}) {
            nlohmann::json j = nlohmann::json::parse(old);
            j["emd"]["stop_rule"] = name;
            QVERIFY2(parse_results_settings_json(j.dump(), "old.h5"), name);
        }
    }

    void otherTextIsNotTheSchema() {
        QVERIFY(!parse_results_settings_json("oadev, taus octave, SD<0.2 + IMF condition", "f"));
        QVERIFY(!parse_results_settings_json("", "f"));
        QVERIFY(!parse_results_settings_json(
            "{\"format\":\"gyroprint-gui-settings/1\",\"estimator\":\"oadev\"}", "f"));
        QVERIFY(!parse_results_settings_json("[1,2]", "f"));
    }

    void malformedIsRejectedNamingTheKey() {
        QString e = problem(edited([](nlohmann::json& j) { j["version"] = 2; }));
        QVERIFY2(e.contains("f.h5: /results@settings") && e.contains("newer Gyroprint") &&
                     e.contains("version 2"),
                 qPrintable(e));
        e = problem(edited([](nlohmann::json& j) { j["emd"].erase("max_sifts"); }));
        QVERIFY2(e.contains("\"emd.max_sifts\": missing"), qPrintable(e));
        e = problem(edited([](nlohmann::json& j) { j["emd"]["max_sifts"] = "many"; }));
        QVERIFY2(e.contains("\"emd.max_sifts\"") && e.contains("expected an integer"),
                 qPrintable(e));
        e = problem(edited([](nlohmann::json& j) { j["estimator"] = "bogus"; }));
        QVERIFY2(e.contains("\"estimator\"") && e.contains("bogus"), qPrintable(e));
        e = problem(edited([](nlohmann::json& j) { j["tau_grid"] = "sometimes"; }));
        QVERIFY2(e.contains("\"tau_grid\""), qPrintable(e));
        e = problem(edited([](nlohmann::json& j) { j["ensemble"]["seed"] = -1; }));
        QVERIFY2(e.contains("\"ensemble.seed\""), qPrintable(e));
        e = problem(edited([](nlohmann::json& j) { j["emd"] = 3; }));
        QVERIFY2(e.contains("\"emd\": expected an object"), qPrintable(e));
        e = problem(edited([](nlohmann::json& j) { j["emd"]["sd_threshold"] = -0.1; }));
        QVERIFY2(e.contains("\"emd.sd_threshold\""), qPrintable(e));
    }

    void resultsFileCarriesTheSettings() {
        test::SyntheticGyro g;
        g.N = 1e-4;
        auto x = test::synthesize_rate(g, 4000, 3);
        const auto r = run_emdav(x, 100, RateUnit::RadPerSec, EmdavSettings{});
        QTemporaryDir dir;
        const std::string path = dir.filePath("run.gyroprint.h5").toStdString();
        write_emdav_results(path, r, {"rec.csv", "unit 7", "gx", results_settings_json(unusual())});
        const auto back = read_emdav_results(path);
        QVERIFY(back.settings);
        QVERIFY(back.settings_problem.empty());
        compareSettings(unusual(), *back.settings);
        // A file of the older CLI: plain text. It still opens; the problem says why there are no settings.
        const std::string old = dir.filePath("old.gyroprint.h5").toStdString();
        write_emdav_results(old, r, {"rec.csv", "unit 7", "gx", "oadev, taus octave, SD<0.2"});
        const auto o = read_emdav_results(old);
        QVERIFY(!o.settings);
        QCOMPARE(o.result.levels.size(), r.levels.size());
        const QString p = QString::fromStdString(o.settings_problem);
        QVERIFY2(p.contains(QString::fromStdString(old)) && p.contains("older Gyroprint") &&
                     p.contains("oadev, taus octave"),
                 qPrintable(p));
        // Malformed schema JSON: opens too, the problem names the key.
        const std::string bad = dir.filePath("bad.gyroprint.h5").toStdString();
        write_emdav_results(
            bad, r,
            {"rec.csv", "", "gx", edited([](nlohmann::json& j) { j["decomposition"] = "fft"; })});
        const auto b = read_emdav_results(bad);
        QVERIFY(!b.settings);
        QVERIFY2(QString::fromStdString(b.settings_problem).contains("\"decomposition\""),
                 b.settings_problem.c_str());
    }
};

QTEST_APPLESS_MAIN(TestResultsSettings)
#include "tst_results_settings.moc"
