#pragma once
/// \file ComparePanel.h
/// The Compare panel: the selected minimum and the ones compared with it
/// (Ctrl-click in the tree), one row each with its colour in the 3D view,
/// its cost and how much dearer it is than the cheapest, and where it
/// differs from the selected one: the robot that moves most differently,
/// how far apart its two poses come and from which moment of playback.

#include <QColor>
#include <QWidget>

#include <vector>

#include "minima/Comparison.h"

class QLabel;
class QTableWidget;

namespace mex {

/// Table of compared minima. It shows what it is given; MainWindow decides
/// what is compared.
class ComparePanel : public QWidget {
    Q_OBJECT
  public:
    /// One minimum of the comparison.
    struct Row {
        QString name;                           ///< As the tree names it ("p0.1").
        QColor color;                           ///< Its ribbon's colour; invalid: none.
        double cost = 0.0;                      ///< Path length on its level.
        std::vector<RobotDeviation> deviation;  ///< Against the first row; empty for it.
    };
    /// Robots whose poses stay this close (metres) move alike: the
    /// tolerance of the deviations' RobotDeviation::from.
    static constexpr double kSameMotion = 0.02;
    /// Table columns.
    enum Column { NameColumn, CostColumn, DearerColumn, RobotColumn, FromColumn, ColumnCount };

    /// An empty panel that says how to compare.
    explicit ComparePanel(QWidget* parent = nullptr);
    /// Shows \p rows, the selected minimum first; fewer than two shows the hint.
    void setRows(const std::vector<Row>& rows);
    /// The table (for tests).
    QTableWidget* table() const { return table_; }

  private:
    QLabel* hint_ = nullptr;
    QTableWidget* table_ = nullptr;
};

}  // namespace mex
