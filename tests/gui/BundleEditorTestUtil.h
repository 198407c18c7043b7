#pragma once
// What the bundle-editor tests share: comparing sequences, reading and
// writing scene files, and the editor's widgets found by object name.

#include <QtTest>

#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTableView>
#include <string>
#include <vector>

#include "BundleDocument.h"
#include "ChoiceDelegate.h"
#include "FiberBundleEditor.h"
#include "scene/SceneLoader.h"

namespace mex::test {

/// The columns of the editor's component table.
enum Column { PresentColumn = 1, GeometryColumn, RadiusColumn, LinksColumn, SpaceColumn };

/// Whether \p a and \p b are the same sequence (source locations aside).
inline bool sameBundle(const BundleSpec& a, const BundleSpec& b) {
    if (a.name != b.name || a.levels.size() != b.levels.size() || a.expected != b.expected ||
        a.samples != b.samples)
        return false;
    for (std::size_t k = 0; k < a.levels.size(); ++k) {
        const auto& ca = a.levels[k].components;
        const auto& cb = b.levels[k].components;
        if (ca.size() != cb.size())
            return false;
        for (std::size_t i = 0; i < ca.size(); ++i)
            if (!sameComponent(ca[i], cb[i]))
                return false;
    }
    return true;
}

/// Robot indices present on each level of \p b.
inline std::vector<std::vector<int>> robotsPerLevel(const BundleSpec& b) {
    std::vector<std::vector<int>> out;
    for (const LevelSpec& l : b.levels) {
        out.emplace_back();
        for (const ComponentSpec& c : l.components)
            out.back().push_back(c.robot);
    }
    return out;
}

/// The bytes of the file \p path.
inline std::string readText(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QByteArray bytes = f.readAll();
    return std::string(bytes.constData(), static_cast<std::size_t>(bytes.size()));
}

/// Writes \p text as the file \p path.
inline bool writeText(const QString& path, const std::string& text) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    return f.write(text.data(), static_cast<qint64>(text.size())) ==
           static_cast<qint64>(text.size());
}

/// Two disk robots, for scene files written by the tests.
inline const char* const kRobots = R"(robots:
  - {name: a, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 0], goal: [1, 0]}
  - {name: b, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 1], goal: [1, 1]}
)";

/// The widgets of a FiberBundleEditor, and the cell edits a user makes.
struct Ui {
    QComboBox* bundles;
    QLineEdit* name;
    QPushButton* newBundle;
    QListWidget* levels;
    QPushButton *add, *remove, *up, *down, *apply, *save;
    QTableView* table;
    QLabel* admissibility;

    explicit Ui(FiberBundleEditor& e)
        : bundles(e.findChild<QComboBox*>("bundleCombo")),
          name(e.findChild<QLineEdit*>("nameEdit")),
          newBundle(e.findChild<QPushButton*>("newBundleButton")),
          levels(e.findChild<QListWidget*>("levelList")),
          add(e.findChild<QPushButton*>("addLevelButton")),
          remove(e.findChild<QPushButton*>("removeLevelButton")),
          up(e.findChild<QPushButton*>("upButton")),
          down(e.findChild<QPushButton*>("downButton")),
          apply(e.findChild<QPushButton*>("applyButton")),
          save(e.findChild<QPushButton*>("saveButton")),
          table(e.findChild<QTableView*>("componentTable")),
          admissibility(e.findChild<QLabel*>("admissibilityLabel")) {}

    bool complete() const {
        return bundles && name && newBundle && levels && add && remove && up && down && apply &&
               save && table && admissibility;
    }
    QModelIndex cell(int robot, int column) const { return table->model()->index(robot, column); }
    bool enabled(int robot, int column) const {
        return table->model()->flags(cell(robot, column)) & Qt::ItemIsEnabled;
    }
    bool present(int robot) const {
        return cell(robot, PresentColumn).data(Qt::CheckStateRole).toInt() == Qt::Checked;
    }
    /// Ticks or clears robot \p robot's Present box, as a click on it does.
    bool setPresent(int robot, bool on) const {
        return table->model()->setData(cell(robot, PresentColumn), on ? Qt::Checked : Qt::Unchecked,
                                       Qt::CheckStateRole);
    }
    /// The texts a cell's combo box offers.
    QStringList choices(int robot, int column) const {
        return cell(robot, column).data(ChoiceDelegate::ChoicesRole).toStringList();
    }
    /// The delegate's editor of a cell, opened as a click on the cell opens it
    /// (closing, and so committing, the one open before); null if the cell
    /// cannot be edited.
    template <typename W>
    W* editor(int robot, int column) const {
        const QModelIndex index = cell(robot, column);
        table->setCurrentIndex(index);
        if (!table->indexWidget(index))
            table->edit(index);
        return qobject_cast<W*>(table->indexWidget(index));
    }
    void click(QPushButton* b) const { QTest::mouseClick(b, Qt::LeftButton); }
};

/// The scene file \p path, loaded.
inline Scene loadFile(const QString& path) {
    Diagnostics d;
    return loadScene(path.toStdString(), d);
}

}  // namespace mex::test
