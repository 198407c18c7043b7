/// \file MainWindowPicking.cpp
/// Picking minima in the 3D view (#16): the ribbon under the pointer gets a
/// halo and its minimum's name and cost show in a tooltip and the status
/// bar; a click selects it, as a click on its tree row does, and Ctrl- or
/// Shift-click adds it to (or takes it out of) the comparison. The view only
/// tells where the pointer is; the overlay knows what it drew there.
#include <QStatusBar>
#include <QToolTip>

#include "ExplorationOverlay.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "SceneView.h"

#include <osg/Viewport>

namespace mex {

namespace {
/// How near (logical pixels) the pointer must be to a ribbon to be on it.
constexpr double kPickRadius = 6.0;
}  // namespace

void MainWindow::connectPicking() {
    connect(treeView_, &MinimaTreeView::selectionSetChanged, this, &MainWindow::updateComparison);
    connect(view_, &SceneView::hovered, this, &MainWindow::hoverAt);
    connect(view_, &SceneView::clicked, this, &MainWindow::clickAt);
    connect(view_, &SceneView::pointerLeft, this, [this] {
        if (overlay_->highlighted().empty())
            return;
        overlay_->setHighlighted({});
        QToolTip::hideText();
        view_->update();
    });
}

int MainWindow::minimumAt(const QPointF& at) const {
    if (selected_ <= 0 || !model_->hasNode(selected_))
        return -1;
    // As SceneView::projectToFramebuffer, with the matrix made once.
    const osg::Matrixd toWindow = view_->worldToWindow();
    const double height = view_->camera()->getViewport()->height();
    const auto hit = overlay_->ribbonAt(
        [&](const osg::Vec3d& p) {
            const osg::Vec3d w = p * toWindow;
            return osg::Vec2d(w.x(), height - w.y());
        },
        osg::Vec2d(at.x(), at.y()), kPickRadius * view_->devicePixelRatioF());
    if (hit.kind == ExplorationOverlay::RibbonHit::Kind::None)
        return -1;
    if (hit.kind == ExplorationOverlay::RibbonHit::Kind::Selected)
        return selected_;
    // Siblings and compared minima are children of the selected one's parent.
    for (int id : model_->children(model_->record(selected_).parent))
        if (model_->record(id).path == hit.path)
            return id;
    return -1;
}

int MainWindow::hoveredMinimum() const {
    const Path& lit = overlay_->highlighted();
    if (lit.empty() || selected_ <= 0 || !model_->hasNode(selected_))
        return -1;
    for (int id : model_->children(model_->record(selected_).parent))
        if (model_->record(id).path == lit)
            return id;
    return -1;
}

void MainWindow::hoverAt(const QPointF& at) {
    const int id = minimumAt(at);
    if (id == hoveredMinimum())
        return;
    overlay_->setHighlighted(id > 0 ? model_->record(id).path : Path{});
    view_->update();
    if (id <= 0) {
        QToolTip::hideText();
        statusBar()->clearMessage();
        return;
    }
    const MinimumRecord& r = model_->record(id);
    const QString what = tr("%1: cost %2%3")
                             .arg(model_->name(id))
                             .arg(r.cost, 0, 'f', 3)
                             .arg(id == selected_ ? tr(" (selected)")
                                                  : tr(", click to select, Ctrl+click to compare"));
    statusBar()->showMessage(what, 4000);
    QToolTip::showText(view_->mapToGlobal((at / view_->devicePixelRatioF()).toPoint()), what,
                       view_);
}

void MainWindow::clickAt(const QPointF& at, Qt::KeyboardModifiers modifiers) {
    const int id = minimumAt(at);
    if (id <= 0)
        return;
    if (modifiers & (Qt::ControlModifier | Qt::ShiftModifier)) {
        if (id != selected_)
            treeView_->toggleSelected(id);  // updateComparison follows
        return;
    }
    treeView_->selectId(id);
}

}  // namespace mex
