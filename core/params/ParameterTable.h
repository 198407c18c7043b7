#pragma once
/// \file ParameterTable.h
/// Every explorer parameter declared once — its scene-file key, session key,
/// command-line flag, range, default, unit and documentation — in the manner
/// of OMPL's ParamSet. The scene loader and writer, sessions, the CLI and the
/// parameter panel all read this table, so that a value one of them accepts
/// every other accepts too.

#include <string>
#include <vector>

#include "params/ExplorerParams.h"

namespace mex {

/// One explorer parameter. Values travel as doubles: every integer parameter
/// (seed up to 2^32 - 1, sample counts up to 10^9) is exact in a double.
struct ParameterSpec {
    /// How a value is written and edited.
    enum class Type {
        Integer,  ///< A whole number.
        Real,     ///< A real number.
        Flag,     ///< On (1) or off (0).
    };
    const char* key;      ///< Key in a scene file's `explorer:` map ("minima").
    const char* jsonKey;  ///< Key in the `parameters` object of sessions and tree files.
    const char* flag;     ///< Command-line option of `explore` ("--minima").
    const char* label;    ///< Short label for forms ("Minima (N)").
    Type type;
    double min;           ///< Smallest value accepted (inclusive).
    double max;           ///< Largest value accepted (inclusive).
    double step;          ///< Step of a spin box.
    const char* unit;     ///< Unit for display ("s"); empty if none.
    const char* special;  ///< What the minimum means when it means something else ("none").
    const char* doc;      ///< One sentence for help texts and tooltips.
    /// Whether a change needs a new explorer (the level contexts depend on it).
    bool rebuildsExplorer;
    double (*get)(const ExplorerParams&);  ///< Reads the parameter.
    void (*set)(ExplorerParams&, double);  ///< Writes the parameter (value within range).

    /// The default value (ExplorerParams' initialiser).
    double defaultValue() const;
    /// Empty if \p value is acceptable, else why not, naming the key given
    /// in \p name (e.g. "'bias' must be between 1e-09 and 1").
    std::string check(double value, const std::string& name) const;
    /// \p value clamped into [min, max] (rounded for integers).
    double clamp(double value) const;
    /// \p value as text: integers without a fraction, reals in the shortest
    /// form that reads back to the same double, flags as true/false.
    std::string format(double value) const;
    /// The range as text ("1 to 1000", "true or false").
    std::string range() const;
};

/// Every explorer parameter, in the order forms and help texts list them.
const std::vector<ParameterSpec>& parameterTable();
/// The parameter with scene-file key \p key, or nullptr.
const ParameterSpec* parameterByKey(const std::string& key);
/// The parameter with session key \p jsonKey, or nullptr.
const ParameterSpec* parameterByJsonKey(const std::string& jsonKey);
/// The parameter with command-line option \p flag, or nullptr.
const ParameterSpec* parameterByFlag(const std::string& flag);
/// Empty if every parameter of \p params is in range, else the first
/// problem (naming the scene-file key).
std::string checkParameters(const ExplorerParams& params);

}  // namespace mex
