#pragma once
/// \file Options.h
/// A small command-line option parser for the CLI's sub-commands.

#include <set>
#include <string>
#include <vector>

#include "params/ExplorerParams.h"

namespace mex::cli {

/// Splits arguments into flags, valued options and positionals, and
/// converts values with messages that name the option.
class Options {
  public:
    /// Parses \p args; \p flags take no value, \p valued take one.
    Options(const std::vector<std::string>& args, const std::set<std::string>& flags,
            const std::set<std::string>& valued);
    /// Whether parsing succeeded (see error()).
    bool ok() const { return error_.empty(); }
    /// The first problem found, with a trailing newline; empty if none.
    const std::string& error() const { return error_; }
    /// Whether \p name was given.
    bool has(const std::string& name) const;
    /// The value of \p name (empty if absent).
    std::string value(const std::string& name) const;
    /// Arguments that are not options.
    const std::vector<std::string>& positional() const { return positional_; }
    /// Reads \p name as a number >= \p min into \p out if given.
    bool number(const std::string& name, double& out, double min);
    /// Reads \p name as an integer >= \p min into \p out if given.
    bool integer(const std::string& name, int& out, int min);
    /// Reads \p name as a non-negative integer into \p out if given.
    bool unsignedInteger(const std::string& name, unsigned& out);
    /// Reads every explorer parameter given by its flag (parameter table)
    /// into \p params, with the table's ranges; false with error() set on
    /// the first bad value.
    bool parameters(ExplorerParams& params);

    /// The flags of every explorer parameter (for the \p valued set).
    static std::set<std::string> parameterFlags();
    /// One help line per explorer parameter: flag, range, unit, default, doc.
    static std::string parameterHelp();

  private:
    std::vector<std::pair<std::string, std::string>> given_;
    std::vector<std::string> positional_;
    std::string error_;
};

}  // namespace mex::cli
