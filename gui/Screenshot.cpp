#include "Screenshot.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QRegularExpression>

#include <iostream>

#include "ExplorationOverlay.h"
#include "SceneView.h"
#include "exploration/Exploration.h"
#include "spaces/PathInterpolator.h"

namespace mex {

QSize parseSize(const QString& text) {
    static const QRegularExpression re(QStringLiteral("^(\\d{1,5})x(\\d{1,5})$"));
    const QRegularExpressionMatch m = re.match(text.trimmed());
    if (!m.hasMatch())
        return QSize();
    const int w = m.captured(1).toInt(), h = m.captured(2).toInt();
    if (w < 16 || h < 16 || w > 16384 || h > 16384)
        return QSize();
    return QSize(w, h);
}

namespace {

/// Explores along \p expandPath and draws the node reached; false with a
/// message on standard error if the path leads nowhere.
bool exploreAndShow(const Exploration& exploration, const QString& expandPath, SceneView& view,
                    ExplorationOverlay& overlay) {
    std::vector<int> indices;
    if (!parseChildPath(expandPath.toStdString(), &indices)) {
        std::cerr << "motion-explorer: --expand wants child indices like 0/1, not '"
                  << expandPath.toStdString() << "'\n";
        return false;
    }
    std::string error;
    std::unique_ptr<Explorer> explorer = exploration.makeExplorer(&error);
    if (!explorer) {
        std::cerr << error << "\n";
        return false;
    }
    const int node = expandAlong(
        *explorer, indices, exploration.params, &error, [&](int id, const ExpansionResult& r) {
            std::cerr << "expanded node " << id << ": " << statusName(r.status) << ", "
                      << explorer->tree().node(id).children.size() << " children\n";
        });
    if (node < 0) {
        std::cerr << "motion-explorer: --expand " << expandPath.toStdString() << ": " << error
                  << "\n";
        return false;
    }
    if (node == 0)
        return true;
    const MinimumNode& n = explorer->tree().node(node);
    const Level& level = exploration.bundle->levels()[n.level];
    std::vector<Path> siblings;
    for (int s : explorer->tree().node(n.parent).children)
        if (s != node)
            siblings.push_back(explorer->tree().node(s).path);
    overlay.showMinimum(level, n.path, siblings);
    view.builder().setConfiguration(PathInterpolator(*exploration.scene, level, n.path).at(0.5));
    return true;
}

}  // namespace

int renderScreenshot(const QString& scenePath, const QString& outPath, const QSize& size,
                     const QString& expandPath) {
    Diagnostics diagnostics;
    Exploration exploration;
    const bool opened =
        openScene(QFile::encodeName(scenePath).toStdString(), {}, &exploration, diagnostics);
    std::cerr << diagnostics.format();
    if (!opened)
        return 1;
    const Scene& scene = *exploration.scene;

    SceneView view;
    std::string error;
    if (!view.setScene(scene, &error)) {
        std::cerr << scenePath.toStdString() << ": error: cannot draw the scene\n" << error;
        return 1;
    }
    ExplorationOverlay overlay(view.builder());
    if (!expandPath.isEmpty() && !exploreAndShow(exploration, expandPath, view, overlay))
        return 1;
    // The view is sized in logical pixels; the PNG should have the size asked for.
    const qreal dpr = view.devicePixelRatioF();
    view.setWindowTitle(QStringLiteral("motion-explorer screenshot"));
    view.setFixedSize(QSize(qRound(size.width() / dpr), qRound(size.height() / dpr)));
    view.show();
    view.fitCamera();

    // grabFramebuffer() would render even without a window; waiting for a
    // real frame makes sure the context, the viewport and the window system
    // all agree first.
    QElapsedTimer clock;
    clock.start();
    while (view.framesDrawn() == 0 && clock.elapsed() < 10000)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    if (view.framesDrawn() == 0) {
        std::cerr << "motion-explorer: error: the 3D view drew no frame within 10 s "
                     "(is there an OpenGL-capable display?)\n";
        return 1;
    }
    QImage image = view.screenshot();
    if (image.isNull()) {
        std::cerr << "motion-explorer: error: could not read back the rendered frame\n";
        return 1;
    }
    if (image.size() != size)
        image = image.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    if (!image.save(outPath, "PNG")) {
        std::cerr << "motion-explorer: error: cannot write " << outPath.toStdString() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace mex
