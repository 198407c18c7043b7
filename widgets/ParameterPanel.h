#pragma once
/// \file ParameterPanel.h
/// The explorer's parameters as a form, one row per entry of the parameter
/// table (core/params/ParameterTable.h), and which fiber bundle of the
/// scene to explore.

#include <QWidget>

#include <vector>

#include "params/ParameterTable.h"
#include "scene/Scene.h"

class QCheckBox;
class QComboBox;

namespace mex {

class ParameterSpinBox;

/// Parameter form. Edits are reported at once; the owner decides when they
/// apply (the next expansion, or a new tree for the bundle and resolution).
/// A value given by setParams() is kept exactly until the user edits its
/// box, so whatever a scene or session holds survives the form.
class ParameterPanel : public QWidget {
    Q_OBJECT
  public:
    /// A form showing the defaults.
    explicit ParameterPanel(QWidget* parent = nullptr);

    /// Fills the form with \p scene's parameters and bundles (first bundle selected).
    void setScene(const Scene& scene);
    /// The parameters shown.
    ExplorerParams params() const;
    /// Shows \p params without emitting signals.
    void setParams(const ExplorerParams& params);
    /// Index of the selected bundle in the scene's list (-1 if none).
    int bundleIndex() const;
    /// Selects bundle \p index without emitting signals.
    void setBundleIndex(int index);
    /// Hides the bundle selector (when a bundle editor takes its place).
    void setBundleSelectorVisible(bool visible);

  signals:
    /// A parameter that applies to the next expansion changed.
    void paramsChanged(const mex::ExplorerParams& params);
    /// The resolution changed (the explorer must be rebuilt).
    void resolutionChanged(double resolution);
    /// Another bundle was chosen.
    void bundleChanged(int index);

  private:
    /// The editor of one table entry: a check box for flags, else a spin box.
    struct Row {
        const ParameterSpec* spec;
        ParameterSpinBox* box = nullptr;
        QCheckBox* check = nullptr;
    };
    void edited(const ParameterSpec& spec, double value);

    std::vector<Row> rows_;
    ExplorerParams values_;
    QComboBox* bundle_;
    QWidget* bundleLabel_ = nullptr;
};

}  // namespace mex
