#include "cli/BenchPlot.h"

#ifdef MEX_HAVE_PLOT
#include <QDir>
#include <QFile>
#include <QGuiApplication>

#include <unistd.h>

#include <memory>

#include "ConvergencePlot.h"
#endif

namespace mex::cli {

#ifdef MEX_HAVE_PLOT

namespace {

/// Text needs a QGuiApplication; a headless tool takes the offscreen
/// platform unless the user chose another.
void ensureGuiApplication() {
    if (QGuiApplication::instance())
        return;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    // Without a login session Qt falls back to /tmp/runtime-USER and says so
    // on stderr; take that folder ourselves, quietly (private, as Qt wants).
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
        const QString dir = QDir::temp().filePath(QStringLiteral("runtime-%1").arg(getuid()));
        if (QDir().mkpath(dir) &&
            QFile::setPermissions(
                dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner))
            qputenv("XDG_RUNTIME_DIR", QFile::encodeName(dir));
    }
    static int argc = 1;
    static char name[] = "motion-explorer-cli";
    static char* argv[] = {name, nullptr};
    static std::unique_ptr<QGuiApplication> app(new QGuiApplication(argc, argv));
}

ConvergenceCurve baselineCurve(const BaselineRun& r, const QString& label, int color) {
    ConvergenceCurve c;
    c.label = label;
    c.colorIndex = color;
    c.baseline = true;
    c.end = r.seconds;
    c.minima = r.minimaOverTime;
    return c;
}

}  // namespace

bool canPlot() {
    return true;
}

bool writeBenchPlot(const std::string& path, const std::string& title, const ExplorerRun& run,
                    const BaselineRun& a, const BaselineRun& b, std::string* error) {
    ensureGuiApplication();
    std::vector<ConvergenceCurve> curves;
    double offset = 0.0;  // levels run one after the other
    for (const LevelStats& l : run.levels) {
        ConvergenceCurve c;
        c.label = QStringLiteral("explorer level %1 (%2 dof)").arg(l.level + 1).arg(l.dof);
        c.colorIndex = l.level;
        c.start = offset;
        c.end = offset + l.seconds;
        for (const auto& [t, n] : l.minimaOverTime)
            c.minima.emplace_back(offset + t, n);
        for (const auto& [t, v] : l.costOverTime)
            c.cost.emplace_back(offset + t, v);
        curves.push_back(c);
        offset += l.seconds;
    }
    const int next = run.levels.empty() ? 0 : run.levels.back().level + 1;
    curves.push_back(baselineCurve(a, QStringLiteral("A: OMPL RRTConnect restarts (full)"), next));
    curves.push_back(baselineCurve(b, QStringLiteral("B: explorer, one level (full)"), next + 1));
    QString message;
    if (!writeConvergencePng(QString::fromStdString(path), QString::fromStdString(title), curves,
                             QSize(960, 540), &message)) {
        if (error)
            *error = message.toStdString();
        return false;
    }
    return true;
}

#else

bool canPlot() {
    return false;
}

bool writeBenchPlot(const std::string&, const std::string&, const ExplorerRun&, const BaselineRun&,
                    const BaselineRun&, std::string* error) {
    if (error)
        *error = "this motion-explorer-cli was built without Qt: --plot is not available";
    return false;
}

#endif

}  // namespace mex::cli
