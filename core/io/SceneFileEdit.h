#pragma once
/// \file SceneFileEdit.h
/// Edits of a scene file's text that keep everything else in it byte for
/// byte: comments, key order and formatting outside the edited section.

#include <string>
#include <vector>

#include "scene/Scene.h"

namespace mex {

/// Byte range [begin, end) of the top-level `bundles:` section of \p sceneText:
/// from the line starting with `bundles:` at column 0 to the next line holding
/// a top-level key (or a document marker). Blank lines and column-0 comments
/// just before that key belong to what follows, not to the section. Both are
/// std::string::npos when the file has no such section.
struct TextSection {
    std::size_t begin = std::string::npos;  ///< First byte of the `bundles:` line.
    std::size_t end = std::string::npos;    ///< One past the section's last line break.
    /// Whether the section was found.
    bool found() const { return begin != std::string::npos; }
};

/// Locates the top-level `bundles:` section of \p sceneText (by text, no YAML parsing).
TextSection findBundlesSection(const std::string& sceneText);

/// The `bundles:` section for \p bundles as YAML text, one line per level, each
/// line ended by \p eol. Every bundle lists its simplified levels only: its last
/// level is dropped when it is the full problem of \p scene (the loader appends
/// it); `expected:` is written when not empty. Returns an empty string and sets
/// \p error when a bundle cannot be written (no name, duplicate name, a robot
/// index outside \p scene, `expected` not counting every level).
std::string bundlesToYaml(const std::vector<BundleSpec>& bundles, const Scene& scene,
                          std::string* error, const std::string& eol = "\n");

/// \p sceneText with only its top-level `bundles:` section replaced by
/// bundlesToYaml(\p bundles), or with that section appended at the end when
/// the file has none (and \p bundles is not empty). Everything outside the
/// section is kept byte for byte. The result is checked to parse as YAML with
/// the bundles in place; on any problem returns an empty string and sets \p error.
std::string replaceBundles(const std::string& sceneText, const std::vector<BundleSpec>& bundles,
                           const Scene& scene, std::string* error);

}  // namespace mex
