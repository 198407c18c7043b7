#include "ParameterPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>

#include <limits>

namespace mex {

namespace {
QDoubleSpinBox* realBox(double lo, double hi, int decimals, double step, const QString& suffix) {
    auto* b = new QDoubleSpinBox;
    b->setRange(lo, hi);
    b->setDecimals(decimals);
    b->setSingleStep(step);
    b->setSuffix(suffix);
    b->setKeyboardTracking(false);
    return b;
}
QSpinBox* intBox(int lo, int hi, const QString& special) {
    auto* b = new QSpinBox;
    b->setRange(lo, hi);
    b->setSpecialValueText(special);
    b->setKeyboardTracking(false);
    return b;
}
}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
    minima_ = intBox(1, 100, QString());
    minima_->setObjectName(QStringLiteral("minimaBox"));
    minima_->setToolTip(tr("N: at most this many new minima per expansion"));
    budget_ = realBox(0.01, 3600.0, 2, 0.1, tr(" s"));
    budget_->setObjectName(QStringLiteral("budgetSecondsBox"));
    budget_->setToolTip(
        tr("t_b: time budget of one expansion (used when no sample budget is set)"));
    samples_ = intBox(0, 100000000, tr("none (use time)"));
    samples_->setObjectName(QStringLiteral("budgetSamplesBox"));
    samples_->setSingleStep(100);
    samples_->setToolTip(
        tr("Samples per expansion; reproducible on any machine. 0 = use the time budget"));
    levelSamples_ = new QCheckBox(tr("Bundle's budget per level"));
    levelSamples_->setObjectName(QStringLiteral("levelSamplesBox"));
    levelSamples_->setToolTip(
        tr("Where the bundle lists samples per level, use those in place of the samples "
           "above (when a sample budget is set)"));
    seed_ = intBox(0, std::numeric_limits<int>::max(), QString());
    seed_->setObjectName(QStringLiteral("seedBox"));
    seed_->setToolTip(tr("Random seed of the exploration"));
    visibility_ = realBox(1e-4, 1.0, 4, 0.01, QString());
    visibility_->setToolTip(
        tr("\u03b4_S = factor \u00b7 \u03bc: visibility radius of the sparse graph"));
    bias_ = realBox(0.0, 1.0, 4, 0.01, QString());
    bias_->setToolTip(
        tr("\u03c1 = factor \u00b7 \u03bc: spread of base samples about the selected minimum"));
    perturbation_ = realBox(0.0, 0.1, 5, 1e-4, QString());
    perturbation_->setToolTip(tr("\u03b5 = factor \u00b7 \u03bc: perturbation of base samples"));
    resolution_ = realBox(1e-4, 0.2, 4, 0.001, QString());
    resolution_->setObjectName(QStringLiteral("resolutionBox"));
    resolution_->setToolTip(
        tr("Motion check step as a fraction of the space's extent; "
           "changing it starts a new tree"));
    bundle_ = new QComboBox;
    bundle_->setObjectName(QStringLiteral("bundleBox"));
    bundle_->setToolTip(tr("Fiber-bundle sequence to explore; changing it starts a new tree"));

    auto* form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto* bundleLabel = new QLabel(tr("Bundle"));
    bundleLabel_ = bundleLabel;
    form->addRow(bundleLabel, bundle_);
    form->addRow(tr("Minima (N)"), minima_);
    form->addRow(tr("Budget"), budget_);
    form->addRow(tr("Samples"), samples_);
    form->addRow(QString(), levelSamples_);
    form->addRow(tr("Seed"), seed_);
    form->addRow(tr("Visibility \u03b4_S/\u03bc"), visibility_);
    form->addRow(tr("Bias \u03c1/\u03bc"), bias_);
    form->addRow(tr("Perturbation \u03b5/\u03bc"), perturbation_);
    form->addRow(tr("Resolution"), resolution_);

    setParams(ExplorerParams());
    auto changed = [this] { emit paramsChanged(params()); };
    for (QSpinBox* b : {minima_, samples_, seed_})
        connect(b, QOverload<int>::of(&QSpinBox::valueChanged), this, changed);
    for (QDoubleSpinBox* b : {budget_, visibility_, bias_, perturbation_})
        connect(b, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, changed);
    connect(levelSamples_, &QCheckBox::toggled, this, changed);
    connect(resolution_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
            &ParameterPanel::resolutionChanged);
    connect(bundle_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            &ParameterPanel::bundleChanged);
}

void ParameterPanel::setScene(const Scene& scene) {
    {
        const QSignalBlocker block(bundle_);
        bundle_->clear();
        for (const BundleSpec& b : scene.bundles)
            bundle_->addItem(QStringLiteral("%1 (%2 levels)")
                                 .arg(QString::fromStdString(b.name))
                                 .arg(b.levels.empty() ? 1 : b.levels.size()));
        bundle_->setCurrentIndex(scene.bundles.empty() ? -1 : 0);
    }
    setParams(scene.params);
}

ExplorerParams ParameterPanel::params() const {
    ExplorerParams p;
    p.minimaPerExpansion = minima_->value();
    p.budgetSeconds = budget_->value();
    p.budgetSamples = samples_->value();
    p.seed = static_cast<unsigned>(seed_->value());
    p.visibilityFactor = visibility_->value();
    p.biasFactor = bias_->value();
    p.perturbationFactor = perturbation_->value();
    p.resolution = resolution_->value();
    p.levelSamples = levelSamples_->isChecked();
    return p;
}

void ParameterPanel::setParams(const ExplorerParams& p) {
    const QSignalBlocker b1(minima_), b2(budget_), b3(samples_), b4(seed_), b5(visibility_),
        b6(bias_), b7(perturbation_), b8(resolution_), b9(levelSamples_);
    minima_->setValue(p.minimaPerExpansion);
    budget_->setValue(p.budgetSeconds);
    samples_->setValue(p.budgetSamples);
    seed_->setValue(static_cast<int>(std::min<unsigned>(p.seed, std::numeric_limits<int>::max())));
    visibility_->setValue(p.visibilityFactor);
    bias_->setValue(p.biasFactor);
    perturbation_->setValue(p.perturbationFactor);
    resolution_->setValue(p.resolution);
    levelSamples_->setChecked(p.levelSamples);
}

int ParameterPanel::bundleIndex() const {
    return bundle_->currentIndex();
}

void ParameterPanel::setBundleIndex(int index) {
    const QSignalBlocker block(bundle_);
    bundle_->setCurrentIndex(index);
}

void ParameterPanel::setBundleSelectorVisible(bool visible) {
    bundle_->setVisible(visible);
    bundleLabel_->setVisible(visible);
}

}  // namespace mex
