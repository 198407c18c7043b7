#include "ParameterSpinBox.h"

#include <QLocale>

namespace mex {

ParameterSpinBox::ParameterSpinBox(const ParameterSpec& spec, QWidget* parent)
    : QDoubleSpinBox(parent), spec_(spec) {
    // QDoubleSpinBox rounds every value to decimals() places. 40 places lie
    // below the spacing of doubles at the table's smallest positive minimum
    // (1e-12, spacing about 2e-28), so no value the table allows is changed.
    setDecimals(spec.type == ParameterSpec::Type::Integer ? 0 : 40);
    setRange(spec.min, spec.max);
    setSingleStep(spec.step);
    if (*spec.unit)
        setSuffix(QStringLiteral(" ") + QString::fromUtf8(spec.unit));
    if (*spec.special)
        setSpecialValueText(QString::fromUtf8(spec.special));
    setKeyboardTracking(false);
    setToolTip(QString::fromUtf8(spec.doc));
    setValue(spec.defaultValue());
}

QString ParameterSpinBox::textFromValue(double value) const {
    return QString::fromStdString(spec_.format(value));
}

QString ParameterSpinBox::stripped(const QString& text) const {
    QString t = text;
    if (!suffix().isEmpty() && t.endsWith(suffix()))
        t.chop(suffix().size());
    return t.trimmed();
}

double ParameterSpinBox::valueFromText(const QString& text) const {
    if (!specialValueText().isEmpty() && text == specialValueText())
        return minimum();
    bool ok = false;
    const double v = QLocale::c().toDouble(stripped(text), &ok);
    return ok ? v : value();
}

QValidator::State ParameterSpinBox::validate(QString& text, int&) const {
    if (!specialValueText().isEmpty() && text == specialValueText())
        return QValidator::Acceptable;
    const QString t = stripped(text);
    if (t.isEmpty())
        return QValidator::Intermediate;
    bool ok = false;
    const double v = QLocale::c().toDouble(t, &ok);
    if (!ok) {
        // "1e", "-", "0." are on their way to a number.
        static const QString partial = QStringLiteral("0123456789.eE+-");
        for (QChar c : t)
            if (!partial.contains(c))
                return QValidator::Invalid;
        return QValidator::Intermediate;
    }
    return spec_.check(v, spec_.key).empty() ? QValidator::Acceptable : QValidator::Intermediate;
}

void ParameterSpinBox::fixup(QString&) const {}

}  // namespace mex
