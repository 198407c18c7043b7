#include "SuggestionDialog.h"

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

namespace mex {

SuggestionDialog::SuggestionDialog(std::shared_ptr<const Scene> scene, QWidget* parent)
    : QDialog(parent), scene_(std::move(scene)), thread_(new SuggestionThread(this)) {
    setWindowTitle(tr("Suggested Sequences"));
    samples_ = new QSpinBox(this);
    samples_->setObjectName(QStringLiteral("trialSamples"));
    samples_->setRange(100, 1000000);
    samples_->setSingleStep(500);
    samples_->setValue(1000);
    samples_->setSuffix(tr(" samples"));
    samples_->setToolTip(tr("Sample budget of every expansion of every trial"));
    runButton_ = new QPushButton(tr("Run Trials"), this);
    runButton_->setObjectName(QStringLiteral("runTrialsButton"));
    table_ = new QTableWidget(0, 6, this);
    table_->setObjectName(QStringLiteral("suggestionTable"));
    table_->setHorizontalHeaderLabels({tr("Sequence"), tr("Levels"), tr("Full-level minima"),
                                       tr("First full minimum (s)"), tr("Collision checks"),
                                       tr("How it was made")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setStretchLastSection(true);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("suggestionStatus"));
    status_->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    useButton_ = buttons->addButton(tr("Use Sequence"), QDialogButtonBox::AcceptRole);
    useButton_->setObjectName(QStringLiteral("useSequenceButton"));
    useButton_->setEnabled(false);

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Trials of"), this));
    top->addWidget(samples_);
    top->addWidget(new QLabel(tr("per expansion, seed 1, ranked by reaching the full problem, "
                                 "then full-level minima, then collision checks"),
                              this),
                   1);
    top->addWidget(runButton_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(table_, 1);
    layout->addWidget(status_);
    layout->addWidget(buttons);
    resize(900, 360);

    connect(runButton_, &QPushButton::clicked, this, [this] { start(samples_->value(), 1); });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(useButton_, &QPushButton::clicked, this, [this] {
        const int row = table_->currentRow();
        if (row >= 0 && row < static_cast<int>(trials_.size()))
            emit chosen(trials_[row].candidate.bundle);
        accept();
    });
    connect(table_, &QTableWidget::itemSelectionChanged, this,
            [this] { useButton_->setEnabled(table_->currentRow() >= 0); });
    connect(thread_, &SuggestionThread::proposed, this, [this](int count, int rejected) {
        status_->setText(tr("%1 sequences to try (%2 proposed were not admissible)...")
                             .arg(count)
                             .arg(rejected));
    });
    connect(thread_, &SuggestionThread::progress, this, [this](int done, int count) {
        status_->setText(tr("trial %1 of %2 done...").arg(done).arg(count));
    });
    connect(thread_, &SuggestionThread::ranked, this, &SuggestionDialog::showRanking);
    // Closing stops the trials after the one running.
    connect(this, &QDialog::finished, thread_, &SuggestionThread::cancel);
}

void SuggestionDialog::start(int samples, unsigned seed) {
    if (thread_->isRunning())
        return;
    samples_->setValue(samples);
    runButton_->setEnabled(false);
    table_->setRowCount(0);
    trials_.clear();
    status_->setText(tr("proposing sequences..."));
    thread_->rank(scene_, TrialSettings{samples, seed});
}

void SuggestionDialog::showRanking(const std::vector<BundleTrial>& trials, bool cancelled) {
    trials_ = trials;
    runButton_->setEnabled(true);
    table_->setRowCount(static_cast<int>(trials.size()));
    for (int row = 0; row < table_->rowCount(); ++row) {
        const BundleTrial& t = trials[row];
        const QString name = QString::fromStdString(t.candidate.bundle.name) +
                             (t.sceneOwn ? tr(" (the scene's own)") : QString());
        const QStringList cells{
            name,
            QString::number(t.candidate.bundle.levels.size()),
            QString::number(t.fullMinima),
            t.secondsToFull >= 0 ? QString::number(t.secondsToFull, 'f', 2) : tr("none"),
            QString::number(static_cast<qulonglong>(t.checks)),
            QString::fromStdString(t.candidate.recipe)};
        for (int c = 0; c < cells.size(); ++c)
            table_->setItem(row, c, new QTableWidgetItem(cells[c]));
    }
    table_->resizeColumnsToContents();
    if (!trials.empty())
        table_->selectRow(0);
    status_->setText(cancelled ? tr("stopped: %1 trials ranked").arg(trials.size())
                               : tr("%1 sequences ranked, best first").arg(trials.size()));
}

}  // namespace mex
