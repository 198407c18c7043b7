/// \file MainWindowExpandToFull.cpp
/// Explore > Expand to Full Problem: the GUI's `explore --auto`, one
/// expansion after the other in the worker, the cheapest new minimum taken
/// each time. Apart from MainWindowExplorer.cpp, which runs one expansion.
#include <QStatusBar>

#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "bundle/FiberBundle.h"

namespace mex {

bool MainWindow::expandToFull(int id) {
    if (!model_->hasNode(id) || !bundle() || model_->record(id).level + 1 >= bundle()->size()) {
        statusBar()->showMessage(tr("Select a node below the full problem to expand."), 5000);
        return false;
    }
    toFull_ = true;
    if (!expandNode(id)) {
        toFull_ = false;
        return false;
    }
    appendLog(tr("Expanding %1 level by level to the full problem").arg(model_->name(id)));
    return true;
}

void MainWindow::continueToFull(int id, const ExpansionResult& result) {
    if (!toFull_)
        return;
    // The cheapest minimum the expansion found, hidden ones aside: the one
    // `explore --auto` would take.
    int next = -1;
    for (int c : model_->children(id))
        if (!model_->isHidden(c) &&
            (next < 0 || model_->record(c).cost < model_->record(next).cost))
            next = c;
    if (result.status == ExpansionResult::Status::Cancelled || next < 0) {
        toFull_ = false;
        appendLog(tr("Expand to full problem stopped at %1: %2")
                      .arg(model_->name(id), QString::fromLatin1(statusName(result.status))));
        return;
    }
    treeView_->selectId(next);
    if (model_->record(next).level + 1 >= bundle()->size()) {
        toFull_ = false;
        appendLog(tr("Reached the full problem: %1, cost %2")
                      .arg(model_->name(next))
                      .arg(model_->record(next).cost, 0, 'f', 3));
        updateActions();
        return;
    }
    if (!expandNode(next))
        toFull_ = false;
}

}  // namespace mex
