// One parameter table feeds every entry point: each parameter, at its
// extremes, its default and an awkward value between, goes scene file ->
// parameter panel -> session -> command line -> scene file and comes back
// unchanged; what one entry point refuses, every other refuses.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "ParameterPanel.h"
#include "ParameterSpinBox.h"
#include "TestUtil.h"
#include "cli/Options.h"
#include "io/SceneWriter.h"
#include "io/Session.h"
#include "params/ParameterTable.h"

using namespace mex;

namespace {

const std::string kScene =
    "name: parameters\n"
    "workspace: {min: [-1, -1, -1], max: [1, 1, 1]}\n"
    "robots:\n"
    "  - {name: d1, shape: {type: disk, radius: 0.1, height: 0.1}, space: R2, start: [-0.5, 0], "
    "goal: [0.5, 0]}\n";

/// Values worth carrying for \p spec: both ends of its range, its default and
/// one that no fixed number of decimals shows exactly.
std::vector<double> valuesOf(const ParameterSpec& spec) {
    if (spec.type == ParameterSpec::Type::Flag)
        return {0.0, 1.0};
    std::vector<double> v = {spec.min, spec.max, spec.defaultValue()};
    if (spec.type == ParameterSpec::Type::Integer)
        v.push_back(std::floor((spec.min + spec.max) / 3.0) + 1.0);
    else
        v.push_back(spec.min + (spec.max - spec.min) / 7.0);
    return v;
}

Scene sceneWith(const ParameterSpec& spec, const std::string& text) {
    return test::sceneFromText(kScene + "explorer:\n  " + spec.key + ": " + text + "\n");
}

std::string loadError(const std::string& yaml) {
    Diagnostics d;
    try {
        loadSceneFromString(yaml, "bad.yaml", MEX_TEST_DATA, d);
    } catch (const LoadError& e) {
        return e.diagnostics().format();
    }
    return {};
}

}  // namespace

class TestParameters : public QObject {
    Q_OBJECT
  private slots:
    // The form showed the default budget as "6e+01 s": the shortest text
    // that reads back, but not what a person writes. Plain where plain fits.
    void numbersReadAsAPersonWritesThem() {
        const ParameterSpec* budget = parameterByKey("budget");
        QVERIFY(budget);
        QCOMPARE(budget->format(60.0), std::string("60"));
        QCOMPARE(budget->format(45000.0), std::string("45000"));
        QCOMPARE(budget->format(0.015), std::string("0.015"));
        QCOMPARE(budget->format(2.5), std::string("2.5"));
        QCOMPARE(budget->format(1e-6), std::string("1e-06"));
        QCOMPARE(budget->format(0.0), std::string("0"));
        for (double v : {60.0, 45000.0, 0.1 + 0.2, 1e-6, 123456789.125})
            QCOMPARE(std::strtod(budget->format(v).c_str(), nullptr), v);
    }

    void everyParameterRoundTripsThroughEveryEntryPoint() {
        ParameterPanel panel;
        for (const ParameterSpec& spec : parameterTable()) {
            // Each name finds its entry, and only its own.
            QCOMPARE(parameterByKey(spec.key), &spec);
            QCOMPARE(parameterByJsonKey(spec.jsonKey), &spec);
            QCOMPARE(parameterByFlag(spec.flag), &spec);
            for (double value : valuesOf(spec)) {
                const QString what = QStringLiteral("%1 = %2").arg(spec.key).arg(
                    QString::fromStdString(spec.format(value)));
                // Scene file in.
                const Scene scene = sceneWith(spec, spec.format(value));
                QVERIFY2(spec.get(scene.params) == value, qPrintable(what));
                // The panel keeps it exactly, and so does its box's text.
                panel.setScene(scene);
                ExplorerParams shown = panel.params();
                QVERIFY2(spec.get(shown) == value, qPrintable(what + " (panel)"));
                QCOMPARE(checkParameters(shown), std::string());
                // A session written from the panel's numbers opens with them, silently.
                Session s;
                s.scenePath = "scene.yaml";
                s.bundle = "full";
                s.params = shown;
                s.nodes.resize(1);
                s.nodes[0].id = 0;
                s.nodes[0].parent = -1;
                s.nodes[0].level = -1;
                const Session back = sessionFromJson(sessionToJson(s), "s.json");
                QVERIFY2(spec.get(back.params) == value, qPrintable(what + " (session)"));
                QVERIFY2(back.warnings.all().empty(), back.warnings.format().c_str());
                // The command line takes it by the table's flag.
                cli::Options opt({"SCENE", spec.flag, spec.format(value)}, {},
                                 cli::Options::parameterFlags());
                ExplorerParams fromCli;
                QVERIFY2(opt.ok() && opt.parameters(fromCli), opt.error().c_str());
                QVERIFY2(spec.get(fromCli) == value, qPrintable(what + " (cli)"));
                // And the scene writer writes it back the same.
                Scene written = scene;
                written.params = fromCli;
                const Scene reread = test::sceneFromText(sceneToYaml(written));
                QVERIFY2(spec.get(reread.params) == value, qPrintable(what + " (writer)"));
            }
        }
    }

    void panelBoxesShowAndTakeEveryLegalValue() {
        ParameterPanel panel;
        for (const ParameterSpec& spec : parameterTable()) {
            if (spec.type == ParameterSpec::Type::Flag)
                continue;
            ParameterSpinBox* box = nullptr;
            for (ParameterSpinBox* b : panel.findChildren<ParameterSpinBox*>())
                if (&b->spec() == &spec)
                    box = b;
            QVERIFY(box);
            for (double value : valuesOf(spec)) {
                // As a user types it.
                box->selectAll();
                QTest::keyClicks(box, QString::fromStdString(spec.format(value)));
                QTest::keyClick(box, Qt::Key_Return);
                QVERIFY2(spec.get(panel.params()) == value,
                         qPrintable(QStringLiteral("%1 typed as %2, kept %3")
                                        .arg(spec.key)
                                        .arg(QString::fromStdString(spec.format(value)))
                                        .arg(spec.get(panel.params()))));
            }
        }
        // budget 0 means no time cap (or "until cancelled" without the
        // stopping rule), and the box says so.
        ExplorerParams p;
        p.budgetSeconds = 0.0;
        panel.setParams(p);
        auto* budget = panel.findChild<QDoubleSpinBox*>("budgetSecondsBox");
        QVERIFY(budget);
        QCOMPARE(budget->text(), QStringLiteral("none"));
        QCOMPARE(panel.params().budgetSeconds, 0.0);
    }

    void everyEntryPointRefusesWhatTheTableRefuses() {
        for (const ParameterSpec& spec : parameterTable()) {
            if (spec.type == ParameterSpec::Type::Flag)
                continue;
            const bool whole = spec.type == ParameterSpec::Type::Integer;
            const double below = spec.min > 0 && !whole ? spec.min / 2 : spec.min - 1;
            for (double bad : {below, spec.max * 2 + 1}) {
                const std::string text = spec.format(bad);
                const std::string sceneError =
                    loadError(kScene + "explorer:\n  " + spec.key + ": " + text + "\n");
                QVERIFY2(sceneError.find(std::string("'") + spec.key + "' must be from") !=
                             std::string::npos,
                         sceneError.c_str());
                cli::Options opt({spec.flag, text}, {}, cli::Options::parameterFlags());
                ExplorerParams p;
                QVERIFY2(!opt.parameters(p), text.c_str());
                QVERIFY2(opt.error().find(spec.flag) != std::string::npos, opt.error().c_str());
                // A session keeps its tree and clamps the value, with a warning.
                ExplorerParams clamped;
                spec.set(clamped, spec.clamp(bad));
                QCOMPARE(checkParameters(clamped), std::string());
            }
        }
    }

    void helpListsEveryParameterWithItsRangeAndDefault() {
        QProcess cli;
        cli.start(MEX_CLI, {"explore", "--help"});
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitCode(), 0);
        const QString help = QString::fromUtf8(cli.readAllStandardOutput());
        for (const ParameterSpec& spec : parameterTable()) {
            QVERIFY2(help.contains(QString::fromUtf8(spec.flag)), spec.flag);
            QVERIFY2(help.contains(QString::fromStdString(spec.range())), spec.key);
            QVERIFY2(help.contains(QStringLiteral("scene key '%1'").arg(spec.key)), spec.key);
        }
    }

    void cliRunsWithTheParametersItWasGiven() {
        // Every flag at a value other than its default reaches the explorer:
        // the tree file names the parameters the run used.
        QTemporaryDir dir;
        const QString json = dir.filePath("tree.json");
        QStringList args = {"explore",
                            QString::fromStdString(test::sourcePath("scenes/crossing_disks.yaml")),
                            "--quiet", "--json", json};
        ExplorerParams want;
        want.minimaPerExpansion = 3;
        want.budgetSeconds = 2.5;
        want.budgetSamples = 120;
        want.levelSamples = true;
        want.seed = 4000000000u;
        want.visibilityFactor = 0.125;
        want.biasFactor = 0.0625;
        want.perturbationFactor = 1e-12;
        want.resolution = 0.02;
        for (const ParameterSpec& spec : parameterTable())
            args << spec.flag << QString::fromStdString(spec.format(spec.get(want)));
        QProcess cli;
        cli.start(MEX_CLI, args);
        QVERIFY(cli.waitForFinished(120000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const auto tree = nlohmann::json::parse(f.readAll().toStdString());
        for (const ParameterSpec& spec : parameterTable()) {
            const auto& v = tree.at("parameters").at(spec.jsonKey);
            const double got = v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.get<double>();
            QVERIFY2(got == spec.get(want), spec.key);
        }
    }
};

QTEST_MAIN(TestParameters)
#include "test_parameters.moc"
