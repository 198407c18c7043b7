/// \file MainWindowCompare.cpp
/// Compare (#16): minima added to the tree's selection by Ctrl-click or
/// Shift-click are drawn over the selected one, each ribbon in a colour of
/// its own with its robots moving with the playback (the selected one keeps
/// its robots' colours); the tree marks their rows in the same colours and the Compare panel lists
/// their costs and where they differ. Apart from MainWindowExplorer.cpp, which selects.
#include "ComparePanel.h"
#include "ExplorationOverlay.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "PlaybackBar.h"
#include "SceneView.h"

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
    view_->update();
}

}  // namespace mex
