// The shape of the code as a specification: core's folders import only the
// folders below them, core has no Qt, widgets never reach into the
// application, and no source file outgrows one sitting.
#include <QDirIterator>
#include <QRegularExpression>
#include <QtTest>
#include <functional>

namespace {

/// Core's folders, lowest first: a folder may include only itself and the
/// folders before it (DESIGN.md section 2: "a core that reads top to bottom").
const QStringList kCoreLayers = {
    "params",       // explorer parameters and their table: plain data
    "geometry",     // shapes and colours
    "kinematics",   // robot models, forward kinematics
    "scene",        // the problem as read from a file, and its reader
    "bundle",       // fiber-bundle sequences, levels, projections, admissibility
    "collision",    // collision checking of a level
    "spaces",       // OMPL spaces of a level, its planning context, paths
    "minima",       // path optimizer, deformation test, the local-minima tree
    "roadmap",      // dense and sparse roadmaps, k shortest paths
    "explorer",     // the explorer's loop
    "io",           // tree export, sessions, scene writing
    "exploration",  // the one way in: scene or session to an explorer
    "bench",        // benchmarks against baselines
};

struct Include {
    QString file;
    int line;
    QString target;
};

QString root() {
    return QStringLiteral(MEX_SOURCE_DIR);
}

QStringList sources(const QString& folder) {
    QStringList out;
    QDirIterator it(root() + "/" + folder, {"*.h", "*.cpp"}, QDir::Files,
                    QDirIterator::Subdirectories);
    while (it.hasNext())
        out << it.next();
    out.sort();
    return out;
}

std::vector<Include> includes(const QString& folder) {
    static const QRegularExpression re(QStringLiteral("^\\s*#\\s*include\\s*[<\"]([^>\"]+)[>\"]"));
    std::vector<Include> out;
    for (const QString& path : sources(folder)) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
            continue;
        int n = 0;
        while (!f.atEnd()) {
            ++n;
            const auto m = re.match(QString::fromUtf8(f.readLine()));
            if (m.hasMatch())
                out.push_back({path.mid(root().size() + 1), n, m.captured(1)});
        }
    }
    return out;
}

/// "file:line includes target" for every include in \p folder that \p breaks
/// a rule, one per line; empty when none does.
QString breaking(const QString& folder, const std::function<bool(const Include&)>& breaks) {
    QStringList bad;
    for (const Include& inc : includes(folder))
        if (breaks(inc))
            bad << QStringLiteral("%1:%2 includes %3").arg(inc.file).arg(inc.line).arg(inc.target);
    return bad.join('\n');
}

}  // namespace

class TestArchitecture : public QObject {
    Q_OBJECT
  private slots:
    void everyCoreFolderIsInTheLayerList() {
        const QStringList folders =
            QDir(root() + "/core").entryList(QDir::Dirs | QDir::NoDotAndDotDot);
        for (const QString& f : folders)
            if (f != "CMakeFiles")
                QVERIFY2(kCoreLayers.contains(f), qPrintable("core/" + f + " has no layer"));
    }

    void coreFoldersIncludeOnlyFoldersBelowThem() {
        const QString upward = breaking("core", [](const Include& inc) {
            const QString from = inc.file.section('/', 1, 1);
            const QString to = inc.target.section('/', 0, 0);
            // Siblings and system headers aside.
            return inc.target.contains('/') && kCoreLayers.contains(to) &&
                   kCoreLayers.indexOf(to) > kCoreLayers.indexOf(from);
        });
        QVERIFY2(upward.isEmpty(), qPrintable(upward));
    }

    void coreHasNoQtAndNoFrontEnd() {
        static const QRegularExpression qt(QStringLiteral("^Q[A-Za-z]|^Qt"));
        const QString bad = breaking("core", [](const Include& inc) {
            return qt.match(inc.target).hasMatch() || inc.target.startsWith("widgets/") ||
                   inc.target.startsWith("gui/") || inc.target.startsWith("cli/");
        });
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
    }

    void widgetsNeverIncludeTheApplication() {
        // gui -> widgets -> core: the widgets know no window, worker or CLI.
        QSet<QString> guiHeaders;
        for (const QString& path : sources("gui"))
            guiHeaders.insert(QFileInfo(path).fileName());
        const QString bad = breaking("widgets", [&](const Include& inc) {
            return guiHeaders.contains(inc.target) || inc.target.startsWith("gui/") ||
                   inc.target.startsWith("cli/");
        });
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
    }

    void theChartPainterNeedsNoWidgets() {
        // plot/ serves the CLI too: QtGui and itself only.
        const QString bad = breaking("plot", [&](const Include& inc) {
            return inc.target.startsWith("QtWidgets") || inc.target.startsWith("QWidget") ||
                   inc.target.contains('/') || inc.target.startsWith("osg");
        });
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        QVERIFY(!sources("plot").isEmpty());
    }

    void theVideoEncoderNeedsNothingButFfmpeg() {
        // video/ takes pixels from any front end: no Qt, no OSG, no core.
        const QString bad = breaking("video", [&](const Include& inc) {
            return inc.target.startsWith('Q') || inc.target.startsWith("osg") ||
                   (inc.target.contains("/") && !inc.target.startsWith("lib"));
        });
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        QVERIFY(!sources("video").isEmpty());
    }

    void noSourceFileIsOver400Lines() {
        QStringList big;
        for (const char* folder : {"core", "plot", "video", "widgets", "gui", "cli"})
            for (const QString& path : sources(folder)) {
                QFile f(path);
                QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
                const int lines = f.readAll().count('\n');
                if (lines > 400)
                    big << QStringLiteral("%1: %2 lines")
                               .arg(path.mid(root().size() + 1))
                               .arg(lines);
            }
        QVERIFY2(big.isEmpty(), qPrintable(big.join('\n')));
    }
};

QTEST_APPLESS_MAIN(TestArchitecture)
#include "test_architecture.moc"
