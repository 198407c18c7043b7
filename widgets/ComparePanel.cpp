#include "ComparePanel.h"

#include <QHeaderView>
#include <QLabel>
#include <QPixmap>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace mex {

ComparePanel::ComparePanel(QWidget* parent) : QWidget(parent) {
    hint_ =
        new QLabel(tr("Ctrl-click minima in the tree to compare them with the selected "
                      "one: each is drawn in its own colour, its robots moving with "
                      "the playback."));
    hint_->setObjectName(QStringLiteral("compareHint"));
    hint_->setWordWrap(true);
    table_ = new QTableWidget(0, ColumnCount);
    table_->setObjectName(QStringLiteral("compareTable"));
    table_->setHorizontalHeaderLabels(
        {tr("Minimum"), tr("Cost"), tr("Dearer"), tr("Differs most in"), tr("From")});
    table_->horizontalHeaderItem(DearerColumn)
        ->setToolTip(tr("How much more it costs than the cheapest compared minimum"));
    table_->horizontalHeaderItem(RobotColumn)
        ->setToolTip(tr("The robot that moves most differently than in the selected minimum, "
                        "and how far apart its two poses come"));
    table_->horizontalHeaderItem(FromColumn)
        ->setToolTip(tr("The moment of playback from which that robot's motions part"));
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(hint_);
    layout->addWidget(table_);
    setRows({});
}

void ComparePanel::setRows(const std::vector<Row>& rows) {
    const bool comparing = rows.size() >= 2;
    hint_->setVisible(!comparing);
    table_->setVisible(comparing);
    table_->setRowCount(comparing ? static_cast<int>(rows.size()) : 0);
    if (!comparing)
        return;
    double cheapest = rows.front().cost;
    for (const Row& r : rows)
        cheapest = std::min(cheapest, r.cost);
    auto cell = [this](int row, int column, const QString& text, Qt::Alignment align) {
        auto* item = new QTableWidgetItem(text);
        item->setTextAlignment(static_cast<int>(align | Qt::AlignVCenter));
        table_->setItem(row, column, item);
        return item;
    };
    for (size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        const int row = static_cast<int>(i);
        // No colour (the selected one draws its robots' own): no swatch,
        // where an invalid colour would fill black.
        QPixmap swatch(12, 12);
        swatch.fill(r.color.isValid() ? r.color : QColor(Qt::transparent));
        QTableWidgetItem* name =
            cell(row, NameColumn, i == 0 ? tr("%1 (selected)").arg(r.name) : r.name, Qt::AlignLeft);
        name->setIcon(QIcon(swatch));
        name->setData(Qt::UserRole, r.color);
        cell(row, CostColumn, QString::number(r.cost, 'f', 4), Qt::AlignRight);
        const double dearer = cheapest > 0 ? 100.0 * (r.cost - cheapest) / cheapest : 0.0;
        cell(row, DearerColumn, QStringLiteral("+%1 %").arg(dearer, 0, 'f', 1), Qt::AlignRight);
        QString robot, from;
        if (i == 0) {
            robot = tr("(compared against)");
        } else if (r.deviation.empty() || r.deviation.front().largest < kSameMotion) {
            robot = tr("moves alike");
        } else {
            const RobotDeviation& d = r.deviation.front();
            robot = tr("%1 (%2 m apart at %3 %)")
                        .arg(QString::fromStdString(d.robot))
                        .arg(d.largest, 0, 'f', 2)
                        .arg(100.0 * d.at, 0, 'f', 0);
            from = QStringLiteral("%1 %").arg(100.0 * std::max(d.from, 0.0), 0, 'f', 0);
        }
        cell(row, RobotColumn, robot, Qt::AlignLeft);
        cell(row, FromColumn, from, Qt::AlignRight);
    }
}

}  // namespace mex
