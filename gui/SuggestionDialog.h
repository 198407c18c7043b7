#pragma once
/// \file SuggestionDialog.h
/// The bundle editor's Suggest: the sequences proposed for the scene and its
/// own, each with what its trial exploration gave, best first; "Use" hands
/// the chosen one to the editor.

#include <QDialog>
#include <memory>
#include <vector>

#include "SuggestionThread.h"

class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace mex {

/// Lists ranked sequences; the ranking runs in a SuggestionThread.
class SuggestionDialog : public QDialog {
    Q_OBJECT
  public:
    /// A dialog for \p scene; the ranking starts with start().
    SuggestionDialog(std::shared_ptr<const Scene> scene, QWidget* parent = nullptr);

    /// Starts the trials with \p samples per expansion and seed \p seed.
    void start(int samples, unsigned seed);
    /// The ranking shown, best first (empty until the trials end).
    const std::vector<BundleTrial>& trials() const { return trials_; }

  signals:
    /// "Use" was pressed with \p bundle selected.
    void chosen(const mex::BundleSpec& bundle);

  private:
    void showRanking(const std::vector<BundleTrial>& trials, bool cancelled);

    std::shared_ptr<const Scene> scene_;
    SuggestionThread* thread_;
    std::vector<BundleTrial> trials_;
    QSpinBox* samples_;
    QTableWidget* table_;
    QLabel* status_;
    QPushButton* runButton_;
    QPushButton* useButton_;
};

}  // namespace mex
