#pragma once
/// \file YamlReader.h
/// Typed reads of YAML nodes that pin every problem to file:line:column.
/// Internal to the scene loader (yaml-cpp is a private dependency of
/// mex_core, so this header is not for use outside core/scene).

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "scene/Diagnostics.h"

namespace mex {

/// Reads YAML nodes while recording every problem with its position. Each read
/// reports what is wrong and returns false rather than throwing, so that the
/// loader can go on and show the user every problem of a file at once.
class YamlReader {
  public:
    /// Reads nodes of \p file; relative paths resolve against \p baseDir and
    /// messages go to \p diagnostics.
    YamlReader(std::string file, std::string baseDir, Diagnostics& diagnostics);

    /// Where \p n stands in the file (1-based); line 0 when yaml-cpp does not know.
    SourceLocation at(const YAML::Node& n) const;
    /// Records an error at \p n.
    void error(const YAML::Node& n, const std::string& message);
    /// Records a warning at \p n.
    void warning(const YAML::Node& n, const std::string& message);
    /// Whether any error was recorded so far.
    bool failed() const;
    /// The messages, for loaders (URDF) that report on their own.
    Diagnostics& diagnostics() { return d_; }

    /// Checks that \p n is a map with only \p allowed keys; \p what names it
    /// in messages. False only when \p n is not a map: an unknown key is
    /// reported but the known ones can still be read.
    bool checkMap(const YAML::Node& n, const std::string& what,
                  const std::set<std::string>& allowed);

    /// A finite number into \p out; \p field names it in messages.
    bool number(const YAML::Node& n, const std::string& field, double& out);
    /// A number greater than zero.
    bool positive(const YAML::Node& n, const std::string& field, double& out);
    /// A whole number.
    bool integer(const YAML::Node& n, const std::string& field, long& out);
    /// A non-empty scalar.
    bool string(const YAML::Node& n, const std::string& field, std::string& out);
    /// A list of numbers whose length is one of \p lengths (empty: any).
    bool vector(const YAML::Node& n, const std::string& field, std::vector<double>& out,
                const std::vector<size_t>& lengths = {});

    /// \p path as written in the file, made absolute against the file's folder.
    std::string resolve(const std::string& path) const;

  private:
    std::string file_;
    std::string baseDir_;
    Diagnostics& d_;
};

}  // namespace mex
