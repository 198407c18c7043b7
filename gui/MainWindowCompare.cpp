/// \file MainWindowCompare.cpp
/// What the view shows beside the selected minimum: its siblings, the
/// legend, and Compare (#16): minima added to the tree's selection by Ctrl-click or
/// Shift-click are drawn over the selected one, each ribbon in a colour of
/// its own with its robots moving with the playback (the selected one keeps
/// its robots' colours); the tree marks their rows in the same colours and the Compare panel lists
/// their costs and where they differ. Apart from MainWindowExplorer.cpp, which selects.
#include "ComparePanel.h"
#include "ConvergencePlot.h"
#include "ExplorationOverlay.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "PlaybackBar.h"
#include "SceneView.h"
#include "ViewLegend.h"

#include <QDockWidget>

namespace mex {

namespace {
QColor toQColor(const osg::Vec4f& c) {
    return QColor::fromRgbF(c.r(), c.g(), c.b());
}
}  // namespace

void MainWindow::updateComparison() {
    // Only minima of the selected one's level share its configuration space.
    std::vector<int> ids;
    if (selected_ > 0 && bundle() && model_->hasNode(selected_)) {
        const int level = model_->record(selected_).level;
        for (int id : treeView_->selectedIds())
            if (id > 0 && id != selected_ && model_->hasNode(id) && !model_->isHidden(id) &&
                model_->record(id).level == level)
                ids.push_back(id);
    }
    std::vector<Path> paths;
    std::map<int, QColor> marks;
    std::vector<ComparePanel::Row> rows;
    if (!ids.empty()) {
        const MinimumRecord& s = model_->record(selected_);
        const Level& level = bundle()->levels()[s.level];
        // The selected one draws each robot in its own colour: no mark.
        rows.push_back({model_->name(selected_), QColor(), s.cost, {}});
        for (size_t i = 0; i < ids.size(); ++i) {
            const MinimumRecord& r = model_->record(ids[i]);
            const QColor color = toQColor(ExplorationOverlay::compareColor(static_cast<int>(i)));
            paths.push_back(r.path);
            marks[ids[i]] = color;
            rows.push_back(
                {model_->name(ids[i]), color, r.cost,
                 compareRobots(scene(), level, s.path, r.path, ComparePanel::kSameMotion)});
        }
    }
    const bool started = compared_.empty() && !ids.empty();
    compared_ = ids;
    overlay_->setCompared(paths);
    overlay_->setMoment(playback_->position());
    model_->setMarks(marks);
    comparePanel_->setRows(rows);
    if (started)
        compareDock_->raise();
    updateLegend();
    view_->update();
}

std::vector<Path> MainWindow::shownSiblings(int id, std::vector<std::string>* names) const {
    std::vector<Path> paths;
    for (int s : model_->children(model_->record(id).parent))
        if (s != id && !model_->isHidden(s)) {
            paths.push_back(model_->record(s).path);
            names->push_back(model_->name(s).toStdString());
        }
    return paths;
}

void MainWindow::updateLegend() {
    std::vector<ViewLegend::Entry> lines;
    if (selected_ > 0 && bundle() && model_->hasNode(selected_)) {
        using Style = ViewLegend::Style;
        const MinimumRecord& s = model_->record(selected_);
        const Level& level = bundle()->levels()[s.level];
        std::vector<QColor> robots, shaded, hands;
        QStringList names, handNames;
        for (const LevelComponent& c : level.components) {
            const Color& k = scene().robots[c.robot].color;
            const float f = SceneGraphBuilder::kRobotRibbonShade;
            robots.push_back(QColor::fromRgbF(k.r, k.g, k.b));
            shaded.push_back(QColor::fromRgbF(k.r * f, k.g * f, k.b * f));
            names << QString::fromStdString(scene().robots[c.robot].name);
            if (SceneGraphBuilder::hasTipTrace(c)) {
                hands.push_back(shaded.back());
                handNames << names.back();
            }
        }
        lines.push_back({Style::Line, shaded,
                         tr("%1, selected: %2").arg(model_->name(selected_), names.join(", "))});
        if (!hands.empty())
            lines.push_back({Style::Dashed, hands, tr("hand of %1").arg(handNames.join(", "))});
        for (size_t i = 0; i < compared_.size(); ++i)
            lines.push_back({Style::Line,
                             {toQColor(ExplorationOverlay::compareColor(static_cast<int>(i)))},
                             tr("%1, compared").arg(model_->name(compared_[i]))});
        int siblings = 0;
        for (int id : model_->children(s.parent))
            siblings += id != selected_ && !model_->isHidden(id) &&
                        std::find(compared_.begin(), compared_.end(), id) == compared_.end();
        if (siblings > 0)
            lines.push_back({Style::Line,
                             {toQColor(ExplorationOverlay::kSiblingColor)},
                             tr("%n other minima of its parent", "", siblings)});
        lines.push_back({Style::Solid, robots, tr("start")});
        lines.push_back({Style::Hatched, robots, tr("goal")});
        lines.push_back(
            {Style::Swatch,
             {convergenceColor(s.level)},
             tr("level %1 (%2 dof), as in the tree and the chart").arg(s.level + 1).arg(s.dof)});
    }
    legend_->setEntries(lines);
}

}  // namespace mex
