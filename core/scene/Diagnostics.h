#pragma once
/// \file Diagnostics.h
/// Errors and warnings about input files, each pinned to file:line:column.

#include <stdexcept>
#include <string>
#include <vector>

namespace mex {

/// Where in an input file a message points. Line and column are 1-based; 0 means unknown.
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
};

/// One message about an input file.
struct Diagnostic {
    enum class Severity { Warning, Error };
    Severity severity = Severity::Error;
    SourceLocation where;
    std::string message;

    /// "file:line:column: error: message", the format compilers use, so that
    /// editors can jump to the place.
    std::string format() const;
};

/// Messages collected while loading; loading carries on after an error where it
/// can, so that the user sees every problem of a file at once.
class Diagnostics {
  public:
    /// Records an error at \p where.
    void error(const SourceLocation& where, const std::string& message);
    /// Records a warning at \p where.
    void warning(const SourceLocation& where, const std::string& message);
    /// Records every message of \p other after these, in its order.
    void append(const Diagnostics& other);
    /// Whether any error was recorded.
    bool hasErrors() const;
    /// All messages in the order they were recorded.
    const std::vector<Diagnostic>& all() const { return items_; }
    /// Every message formatted, one per line.
    std::string format() const;

  private:
    std::vector<Diagnostic> items_;
};

/// Thrown when an input cannot be used at all; carries every message found.
class LoadError : public std::runtime_error {
  public:
    explicit LoadError(Diagnostics diagnostics);
    /// The messages that made loading fail.
    const Diagnostics& diagnostics() const { return diagnostics_; }

  private:
    Diagnostics diagnostics_;
};

}  // namespace mex
