#pragma once
/// \file FiberBundleEditor.h
/// Editor of a scene's fiber-bundle sequences: levels and, per level and
/// robot, presence, geometry and space; a live admissibility check with the
/// core's message; undo and redo; saving into the scene file.

#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "BundleDocument.h"
#include "scene/Scene.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTableView;
class QUndoStack;

namespace mex {

class LevelTableModel;

/// Edits the fiber-bundle sequences of one scene. Every edit is a command on
/// undoStack(). The sequence's last level is the full problem and is shown
/// read-only; the levels before it are the simplifications. Apply hands the
/// edited sequence on (only while it is admissible); Save writes the sequences
/// that changed into the scene file, each in place of its own entry, keeping
/// the rest of the file byte for byte (writeBundleEdits in io/SceneFileEdit.h).
class FiberBundleEditor : public QWidget {
    Q_OBJECT

  public:
    /// An editor with no scene.
    explicit FiberBundleEditor(QWidget* parent = nullptr);

    /// Edits the sequences of \p scene, read from the file \p scenePath (where
    /// Save writes). Clears the undo history; selects the scene's first sequence.
    void setScene(const mex::Scene& scene, const QString& scenePath);
    /// Edits the sequence named \p name; false (nothing changes) if there is none.
    bool selectBundleNamed(const std::string& name);
    /// The sequence being edited, base level first, the full problem last.
    mex::BundleSpec currentBundle() const;
    /// The undo stack holding every edit.
    QUndoStack* undoStack();
    /// Whether currentBundle() is admissible (FiberBundle::build accepts it).
    bool isAdmissible() const;
    /// The core's first error about currentBundle(), or "admissible".
    QString admissibilityMessage() const;
    /// Adds \p spec as a new sequence (undoable) and selects it; a name the
    /// scene already has gets a number.
    void addSequence(const mex::BundleSpec& spec);
    /// The tree explores \p spec: its sequence is marked in the list, and a
    /// line under it says when the sequence shown is not the one explored
    /// (another one, or edits not applied), since only Apply explores it.
    void setExplored(const mex::BundleSpec& spec);
    /// Whether the sequence shown is the one explored, edits included
    /// (true when nothing is explored).
    bool showsExplored() const;

  signals:
    /// Apply was pressed while the sequence is admissible; \p bundle is currentBundle().
    void applyRequested(const mex::BundleSpec& bundle);
    /// The edited sequences were written into the scene file \p path.
    void saved(const QString& path);
    /// The edited sequence changed (an edit, undo, redo or another sequence selected).
    void changed();
    /// Suggest was pressed: the window proposes sequences for the scene.
    void suggestRequested();

  private:
    void selectBundle(int index);
    void onEdited(int bundle, int level);
    void onBundlesChanged();
    void refresh();
    void refreshLevels();
    void refreshTable();
    void checkAdmissibility();
    int lastLevel() const;

    void newBundle();
    void deleteBundle();
    /// Marks the explored sequence in the list and says whether the shown one is it.
    void refreshExplored();
    void renameBundle();
    void addLevel();
    void removeLevel();
    void moveLevel(int delta);
    void apply();
    void save();
    void showStatus(const QString& text, bool error);

    /// Shared with model_, which may still be asked for data while the
    /// editor's members are being destroyed.
    std::shared_ptr<const Scene> scene_ = std::make_shared<const Scene>();
    QString scenePath_;
    /// The sequences as the scene file holds them: since setScene() or the last
    /// save; inFile_[i] is what doc_'s sequence i was (sequences are only appended).
    std::vector<BundleSpec> inFile_;
    std::vector<int> inFileKeys_;  ///< doc_'s origin() keys of inFile_'s entries.
    std::optional<BundleSpec> explored_;
    BundleDocument* doc_;
    QUndoStack* undo_;
    LevelTableModel* model_;  ///< The robots of the shown level, for table_.
    int current_ = -1;        ///< Index of the edited sequence in doc_.
    int level_ = 0;           ///< Level shown in the component table.
    bool admissible_ = false;
    QString message_;

    QComboBox* bundleCombo_;
    QLineEdit* nameEdit_;
    QPushButton* newButton_;
    QPushButton* deleteButton_;
    QLabel* exploredLabel_;
    QPushButton* suggestButton_;
    QListWidget* levelList_;
    QPushButton* addButton_;
    QPushButton* removeButton_;
    QPushButton* upButton_;
    QPushButton* downButton_;
    QTableView* table_;
    QLabel* admissibility_;
    QPushButton* applyButton_;
    QPushButton* saveButton_;
    QLabel* status_;
};

}  // namespace mex
