#include "ParameterPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>

#include "ParameterSpinBox.h"

namespace mex {

namespace {
/// "budget_samples" -> "budgetSamplesBox": stable object names for tests and scripts.
QString objectNameOf(const ParameterSpec& spec) {
    QString name;
    bool upper = false;
    for (const char* c = spec.jsonKey; *c; ++c) {
        if (*c == '_') {
            upper = true;
            continue;
        }
        name += upper ? QChar(*c).toUpper() : QChar(*c);
        upper = false;
    }
    return name + QStringLiteral("Box");
}
}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
    bundle_ = new QComboBox;
    bundle_->setObjectName(QStringLiteral("bundleBox"));
    bundle_->setToolTip(tr("Fiber-bundle sequence to explore; changing it starts a new tree"));

    auto* form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto* bundleLabel = new QLabel(tr("Bundle"));
    bundleLabel_ = bundleLabel;
    form->addRow(bundleLabel, bundle_);
    for (const ParameterSpec& spec : parameterTable()) {
        Row row{&spec};
        const QString label = QString::fromUtf8(spec.label);
        if (spec.type == ParameterSpec::Type::Flag) {
            row.check = new QCheckBox(label);
            row.check->setObjectName(objectNameOf(spec));
            row.check->setToolTip(QString::fromUtf8(spec.doc));
            form->addRow(QString(), row.check);
            connect(row.check, &QCheckBox::toggled, this,
                    [this, &spec](bool on) { edited(spec, on ? 1.0 : 0.0); });
        } else {
            row.box = new ParameterSpinBox(spec);
            row.box->setObjectName(objectNameOf(spec));
            form->addRow(label, row.box);
            connect(row.box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
                    [this, &spec](double v) { edited(spec, v); });
        }
        rows_.push_back(row);
    }
    setParams(ExplorerParams());
    connect(bundle_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            &ParameterPanel::bundleChanged);
}

void ParameterPanel::edited(const ParameterSpec& spec, double value) {
    spec.set(values_, spec.clamp(value));
    if (spec.rebuildsExplorer)
        emit resolutionChanged(values_.resolution);
    else
        emit paramsChanged(values_);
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
    return values_;
}

void ParameterPanel::setParams(const ExplorerParams& p) {
    values_ = p;
    for (const Row& row : rows_) {
        const double v = row.spec->get(p);
        if (row.check) {
            const QSignalBlocker block(row.check);
            row.check->setChecked(v != 0.0);
        } else {
            const QSignalBlocker block(row.box);
            row.box->setValue(v);
        }
    }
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
