#pragma once
/// \file ParameterSpinBox.h
/// A spin box for one explorer parameter, configured from its entry in the
/// parameter table: the table's range, step, unit and special value, and a
/// text that shows every legal value as it is (0.15, 1e-12, 4294967295)
/// instead of rounding it to a fixed number of decimals.

#include <QDoubleSpinBox>

#include "params/ParameterTable.h"

namespace mex {

/// Spin box over the whole range of one ParameterSpec (integers and reals).
class ParameterSpinBox : public QDoubleSpinBox {
    Q_OBJECT
  public:
    /// A box for \p spec (not a flag), showing its default.
    explicit ParameterSpinBox(const ParameterSpec& spec, QWidget* parent = nullptr);

    /// The parameter it edits.
    const ParameterSpec& spec() const { return spec_; }

    /// Shortest text that reads back as \p value (the table's format).
    QString textFromValue(double value) const override;
    /// The number in \p text (C locale, scientific notation allowed).
    double valueFromText(const QString& text) const override;
    /// Acceptable when \p text holds a number in range, Intermediate while typing.
    QValidator::State validate(QString& text, int& pos) const override;
    /// Leaves what the user typed as it is on focus-out when it is invalid.
    void fixup(QString& text) const override;

  private:
    QString stripped(const QString& text) const;

    const ParameterSpec& spec_;
};

}  // namespace mex
