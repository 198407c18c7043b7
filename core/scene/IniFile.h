#pragma once
/// \file IniFile.h
/// INI text as OMPL.app's problem files are written, read with the line of
/// every entry so that messages can point at it.

#include <string>
#include <vector>

#include "scene/Diagnostics.h"

namespace mex {

/// One `key = value` line of an INI file.
struct IniEntry {
    std::string section;  ///< Section it belongs to, lower case.
    std::string key;  ///< Key, lower case (Python's configparser, which OMPL.app uses, folds case).
    std::string value;  ///< Value with surrounding blanks removed.
    int line = 0;       ///< 1-based line of the key.
};

/// One `[section]` header.
struct IniSection {
    std::string name;  ///< Lower case.
    int line = 0;      ///< 1-based line of the header.
};

/// The entries and sections of an INI text, in file order.
struct IniFile {
    std::vector<IniSection> sections;
    std::vector<IniEntry> entries;

    /// The section called \p name, or nullptr.
    const IniSection* section(const std::string& name) const;
    /// The entry \p key of \p section, or nullptr.
    const IniEntry* find(const std::string& section, const std::string& key) const;
};

/// Reads INI text as configparser does: `[section]` headers, `key = value` or
/// `key: value` lines, whole-line `;` and `#` comments, blank lines, and
/// indented lines continuing the value above. A line of any other form, an
/// entry before the first section and a key or section given twice are errors
/// in \p diagnostics at their line of \p file; reading goes on past them.
IniFile readIni(const std::string& text, const std::string& file, Diagnostics& diagnostics);

}  // namespace mex
