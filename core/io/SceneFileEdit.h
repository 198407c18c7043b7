#pragma once
/// \file SceneFileEdit.h
/// Edits of a scene file's text that keep everything else in it byte for
/// byte: comments, key order and formatting outside the edited part. What is
/// written comes from SceneWriter.h, so a bundle is written one way.

#include <string>
#include <vector>

#include "io/SceneWriter.h"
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

/// \p sceneText with only its top-level `bundles:` section replaced by
/// bundlesToYaml(\p bundles), or with that section appended at the end when
/// the file has none (and \p bundles is not empty). Everything outside the
/// section is kept byte for byte. The result is checked to parse as YAML with
/// the bundles in place; on any problem returns an empty string and sets \p error.
std::string replaceBundles(const std::string& sceneText, const std::vector<BundleSpec>& bundles,
                           const Scene& scene, std::string* error);

/// \p sceneText with only the entry of its top-level `bundles:` list named
/// \p oldName replaced by \p bundle; appended at the end of the section when
/// no entry has that name (the section is added when the file has none).
/// Every other byte is kept: other entries, comments between and inside them.
/// In the entry itself the comment lines, the trailing comments of its keys
/// and the lines of levels that are still there stay as they are; changed
/// lines are written by bundleToYaml(), `expected:` and `samples:` only when
/// \p bundle has them. An entry that reads back as \p bundle is left byte for
/// byte. The result is checked with the scene loader's own bundle reading; on
/// any problem (a bundle that cannot be written, a name used twice, a
/// `bundles:` section in flow form) returns an empty string and sets \p error.
std::string replaceBundle(const std::string& sceneText, const std::string& oldName,
                          const BundleSpec& bundle, const Scene& scene, std::string* error);

/// \p sceneText with the bundle edits from \p before (what the file holds) to
/// \p after written in, as replaceBundle() writes one: after[i] is the edited
/// before[i] (a rename keeps its place), entries of \p after past the end of
/// \p before are new and appended, entries of \p before past the end of
/// \p after are removed. Bundles that did not change keep their text byte for
/// byte. A `bundles:` section in flow form is rewritten whole, by
/// replaceBundles(). On any problem returns an empty string and sets \p error.
std::string writeBundleEdits(const std::string& sceneText, const std::vector<BundleSpec>& before,
                             const std::vector<BundleSpec>& after, const Scene& scene,
                             std::string* error);

/// As writeBundleEdits() above, for edits that also delete sequences
/// anywhere in the list: after[i] is the edited before[origins[i]], or new
/// (appended) where origins[i] is -1; entries of \p before that no origin
/// names are removed. \p origins holds one index per entry of \p after.
std::string writeBundleEdits(const std::string& sceneText, const std::vector<BundleSpec>& before,
                             const std::vector<BundleSpec>& after, const std::vector<int>& origins,
                             const Scene& scene, std::string* error);

}  // namespace mex
