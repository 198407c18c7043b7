#include "HeadlessRender.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QRegularExpression>

#include <iostream>

#include "ExplorationOverlay.h"
#include "SceneView.h"
#include "VideoRecorder.h"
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
bool exploreAndShow(const Exploration& exploration, const QString& expandPath,
                    const QString& compare, SceneView& view, ExplorationOverlay& overlay,
                    PathInterpolator* played) {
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
    if (node == 0) {
        if (compare.isEmpty())
            return true;
        std::cerr << "motion-explorer: --compare needs --expand to reach a minimum\n";
        return false;
    }
    const MinimumNode& n = explorer->tree().node(node);
    const Level& level = exploration.bundle->levels()[n.level];
    std::vector<Path> siblings;
    for (int s : explorer->tree().node(n.parent).children)
        if (s != node)
            siblings.push_back(explorer->tree().node(s).path);
    overlay.showMinimum(level, n.path, siblings);
    const std::vector<int>& family = explorer->tree().node(n.parent).children;
    std::vector<Path> compared;
    for (const QString& k : compare.split(',', Qt::SkipEmptyParts)) {
        bool ok = false;
        const int i = k.trimmed().toInt(&ok);
        if (!ok || i < 0 || i >= static_cast<int>(family.size()) || family[i] == node) {
            std::cerr << "motion-explorer: --compare " << compare.toStdString() << ": '"
                      << k.toStdString() << "' is not another child of the minimum's parent (0 to "
                      << family.size() - 1 << ")\n";
            return false;
        }
        compared.push_back(explorer->tree().node(family[i]).path);
    }
    overlay.setCompared(compared);
    *played = PathInterpolator(*exploration.scene, level, n.path);
    view.builder().setConfiguration(played->at(0.5));
    overlay.setMoment(0.5);
    return true;
}

/// A scene drawn off the user's sight, and the minimum chosen in it.
struct Headless {
    Exploration exploration;
    std::unique_ptr<SceneView> view;
    std::unique_ptr<ExplorationOverlay> overlay;
    PathInterpolator played;  ///< Empty when the root was taken.
};

/// Opens \p scenePath, explores along \p expandPath, shows the view at
/// \p size and waits for its first frame; false after a message on standard
/// error.
bool prepare(const QString& scenePath, const QSize& size, const QString& expandPath,
             const QString& compare, Headless* h) {
    Diagnostics diagnostics;
    const bool opened =
        openScene(QFile::encodeName(scenePath).toStdString(), {}, &h->exploration, diagnostics);
    std::cerr << diagnostics.format();
    if (!opened)
        return false;
    h->view = std::make_unique<SceneView>();
    SceneView& view = *h->view;
    std::string error;
    if (!view.setScene(*h->exploration.scene, &error)) {
        std::cerr << scenePath.toStdString() << ": error: cannot draw the scene\n" << error;
        return false;
    }
    h->overlay = std::make_unique<ExplorationOverlay>(view.builder());
    if (!expandPath.isEmpty() &&
        !exploreAndShow(h->exploration, expandPath, compare, view, *h->overlay, &h->played))
        return false;
    // The view is sized in logical pixels; the output should have the size asked for.
    const qreal dpr = view.devicePixelRatioF();
    view.setWindowTitle(QStringLiteral("motion-explorer headless"));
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
        return false;
    }
    return true;
}

}  // namespace

int renderScreenshot(const QString& scenePath, const QString& outPath, const QSize& size,
                     const QString& expandPath, const QString& compare) {
    if (!compare.isEmpty() && expandPath.isEmpty()) {
        std::cerr << "motion-explorer: --compare needs --expand to reach a minimum\n";
        return 1;
    }
    Headless h;
    if (!prepare(scenePath, size, expandPath, compare, &h))
        return 1;
    QImage image = h.view->screenshot();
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

int renderVideo(const QString& scenePath, const QString& outPath, const QSize& size,
                const QString& expandPath, int fps, const QString& compare) {
    Headless h;
    if (!prepare(scenePath, size, expandPath, compare, &h))
        return 1;
    if (h.played.empty()) {
        std::cerr << "motion-explorer: --video plays a minimum: give --expand I/J/... to reach "
                     "one (the root has no path)\n";
        return 2;
    }
    QString error;
    VideoSettings settings;
    settings.fps = fps;
    settings.atMoment = [&h](double s) { h.overlay->setMoment(s); };
    if (!recordPath(*h.view, h.played, outPath, settings, &error)) {
        std::cerr << error.toStdString() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace mex
