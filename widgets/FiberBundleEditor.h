#pragma once
/// \file FiberBundleEditor.h
/// Editor of a scene's fiber-bundle sequences: levels and, per level and
/// robot, presence, geometry and space; a live admissibility check with the
/// core's message; undo and redo; saving into the scene file.

#include <QString>
#include <QWidget>
#include <vector>

#include "BundleCommands.h"
#include "scene/Scene.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QUndoStack;

namespace mex {

/// Edits the fiber-bundle sequences of one scene. Every edit is a command on
/// undoStack(). The sequence's last level is the full problem and is shown
/// read-only; the levels before it are the simplifications. Apply hands the
/// edited sequence on (only while it is admissible); Save writes every
/// sequence into the scene file, keeping the rest of the file byte for byte.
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

  signals:
    /// Apply was pressed while the sequence is admissible; \p bundle is currentBundle().
    void applyRequested(const mex::BundleSpec& bundle);
    /// The sequences were written into the scene file \p path.
    void saved(const QString& path);
    /// The edited sequence changed (an edit, undo, redo or another sequence selected).
    void changed();

  private:
    /// Widgets of one robot's row in the component table.
    struct RobotRow {
        QCheckBox* present = nullptr;
        QComboBox* geometry = nullptr;
        QDoubleSpinBox* radius = nullptr;
        QSpinBox* links = nullptr;
        QComboBox* space = nullptr;
        std::vector<SpaceSpec> spaces;  ///< What \ref space offers, in its order.
    };

    void buildRows();
    void selectBundle(int index);
    void onEdited(int bundle, int level);
    void onBundlesChanged();
    void refresh();
    void refreshLevels();
    void refreshRows();
    void checkAdmissibility();
    int lastLevel() const;

    void newBundle();
    void renameBundle();
    void addLevel();
    void removeLevel();
    void moveLevel(int delta);
    void setPresent(int robot, bool present);
    void setGeometry(int robot);
    void setRadius(int robot);
    void setLinks(int robot);
    void setSpace(int robot);
    void editComponent(int robot, const ComponentSpec& component, int mergeKey);
    void apply();
    void save();
    void showStatus(const QString& text, bool error);

    Scene scene_;
    QString scenePath_;
    BundleDocument* doc_;
    QUndoStack* undo_;
    int current_ = -1;  ///< Index of the edited sequence in doc_.
    int level_ = 0;     ///< Level shown in the component table.
    bool admissible_ = false;
    QString message_;

    QComboBox* bundleCombo_;
    QLineEdit* nameEdit_;
    QPushButton* newButton_;
    QListWidget* levelList_;
    QPushButton* addButton_;
    QPushButton* removeButton_;
    QPushButton* upButton_;
    QPushButton* downButton_;
    QTableWidget* table_;
    QLabel* admissibility_;
    QPushButton* applyButton_;
    QPushButton* saveButton_;
    QLabel* status_;
    std::vector<RobotRow> rows_;
};

}  // namespace mex
