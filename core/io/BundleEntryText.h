#pragma once
/// \file BundleEntryText.h
/// The entries of a scene file's top-level `bundles:` list as text: where
/// each one stands, and one rewritten line by line so that what did not change
/// keeps its bytes. Internal to SceneFileEdit.cpp (yaml-cpp is a private
/// dependency of mex_core, so this header is not for use outside core).

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "io/SceneFileEdit.h"
#include "scene/Diagnostics.h"
#include "scene/Scene.h"

namespace mex::bundletext {

/// One line of a text.
struct Line {
    std::size_t begin = 0, end = 0;  ///< Its bytes, line break included.
    std::string body;                ///< The line without its break.
    std::string eol;                 ///< Its break: "\n", "\r\n" or none at the end.
};

/// The line break of \p text: that of its first line.
std::string eolOf(const std::string& text);

/// The lines of text[from, to).
std::vector<Line> linesOf(const std::string& text, std::size_t from, std::size_t to);

/// Where the trailing comment of \p body begins, the blanks before its `#`
/// included; body.size() when there is none. Quoted scalars are skipped.
std::size_t commentStart(const std::string& body);

/// What the `bundles:` line \p head holds after the key, comment and blanks left out.
std::string headValue(const std::string& head);

/// The entries of a file's top-level `bundles:` list, found by text and
/// checked against what YAML reads.
struct Entries {
    TextSection section;                   ///< The `bundles:` section, if any.
    std::vector<Line> lines;               ///< The section's; lines[0] is `bundles:`.
    std::size_t indent = 2;                ///< Column of the entries' dashes.
    std::vector<std::size_t> first, last;  ///< Lines [first, last) of each entry.
    std::vector<std::string> names;        ///< Each entry's name.
    std::vector<YAML::Node> nodes;         ///< Each entry as YAML reads it.

    /// Index of the first entry called \p name, or -1.
    int indexOf(const std::string& name) const {
        const auto it = std::find(names.begin(), names.end(), name);
        return it == names.end() ? -1 : static_cast<int>(it - names.begin());
    }
};

/// Finds the entries of `bundles:` in \p text. Comment lines and blank lines
/// between two entries belong to the next one unless indented deeper than its
/// dash. False (and \p error) when \p text is not a YAML map or the section is
/// not a block list (\p flow is set when it is a flow list).
bool locate(const std::string& text, Entries* e, std::string* error, bool* flow = nullptr);

/// The entries \p nodes as the scene loader reads them for \p scene's robots,
/// nothing where one does not read (its messages go to \p d).
std::vector<std::optional<BundleSpec>> readEntries(const std::vector<YAML::Node>& nodes,
                                                   const Scene& scene, Diagnostics& d);

/// The lines of bundleToYaml() for one bundle, by what they hold.
struct Written {
    std::string name;                 ///< `name: X`
    std::vector<std::string> levels;  ///< Each level's flow list.
    std::string expected, samples;    ///< `expected: [..]`, `samples: [..]`, or empty.
};

/// What bundleToYaml() writes for \p b.
Written writtenLines(const BundleSpec& b, const Scene& scene);

/// The entry \p block (its lines, read as \p was) rewritten for \p now: its
/// comment lines, its keys' trailing comments and the lines of levels still
/// there are kept (the i-th level line is was.levels[i]), a changed line is
/// written as bundleToYaml() writes it, a list \p now does not have is dropped.
/// Empty when the entry has a form this does not follow line by line (a flow
/// map, a list across lines).
std::string mergeEntry(const std::vector<Line>& block, const Written& was, const Written& now,
                       const std::string& eol);

}  // namespace mex::bundletext
