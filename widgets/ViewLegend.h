#pragma once
/// \file ViewLegend.h
/// The legend over the 3D view: what each colour and line style drawn there
/// stands for (the selected minimum's robots, its siblings, the compared
/// minima, the ghosts), each line with the name the tree gives it, and a
/// swatch of the level's colour in the convergence chart. Paints only;
/// whoever selects tells it what is drawn.

#include <QColor>
#include <QString>
#include <QWidget>

#include <vector>

namespace mex {

/// A translucent box of legend lines in the top-right corner of its parent
/// (it follows the parent's size). Mouse events go through to the view.
class ViewLegend : public QWidget {
    Q_OBJECT
  public:
    /// How one line draws its sample.
    enum class Style {
        Line,     ///< A solid stroke (a ribbon).
        Dashed,   ///< A dashed stroke (a mobile manipulator's hand).
        Solid,    ///< A filled translucent square (a start ghost).
        Hatched,  ///< A hatched square (a goal ghost).
        Swatch,   ///< A small filled square (a level's chart colour).
    };
    /// One line: samples of \p colors (several: one per robot) and a text.
    struct Entry {
        Style style = Style::Line;
        std::vector<QColor> colors;
        QString text;
    };

    /// An empty legend over \p view (hidden until it has entries).
    explicit ViewLegend(QWidget* view);

    /// Replaces the lines; none hides the legend.
    void setEntries(const std::vector<Entry>& entries);
    /// The lines shown.
    const std::vector<Entry>& entries() const { return entries_; }
    /// Shows the legend when it has lines and \p on; hides it otherwise.
    void setWanted(bool on);
    /// Whether the user wants the legend (View > Legend).
    bool isWanted() const { return wanted_; }

    QSize sizeHint() const override;

  protected:
    void paintEvent(QPaintEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    /// Puts the box in the parent's top-right corner at its size hint.
    void place();

    std::vector<Entry> entries_;
    bool wanted_ = true;
};

}  // namespace mex
