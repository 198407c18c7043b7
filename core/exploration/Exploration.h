#pragma once
/// \file Exploration.h
/// The one way into an exploration, for every front end (the application,
/// its screenshot mode and every CLI command): a scene file or a session in;
/// the scene, the fiber bundle with its levels built, the parameters and the
/// tree to restore out, every problem reported with file, line and field.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "explorer/Explorer.h"
#include "io/Session.h"

namespace mex {

/// A problem opened for exploring: everything an Explorer is made from.
struct Exploration {
    std::shared_ptr<const Scene> scene;         ///< The scene as loaded now.
    BundleSpec spec;                            ///< The bundle explored.
    std::shared_ptr<const FiberBundle> bundle;  ///< Its levels, built and admissible.
    ExplorerParams params;                      ///< Scene's parameters, or the session's.
    /// The tree to restore (from a session); empty for a fresh tree.
    std::vector<MinimumNode> nodes;
    int selected = -1;           ///< Selected node of the session, -1 for none.
    std::vector<double> camera;  ///< The session's view (may be empty).
    std::string sessionPath;     ///< The session it came from; empty for a scene.
    /// Where the bundle came from (a session may carry levels the scene lacks).
    SessionBundleSource bundleSource = SessionBundleSource::Scene;

    /// A new explorer over the bundle with the tree restored (Explorer::restoreTree);
    /// nullptr with \p error naming the session when the tree does not fit.
    /// \p invalid gets the number of restored minima that collide now.
    std::unique_ptr<Explorer> makeExplorer(std::string* error, int* invalid = nullptr) const;
};

/// Loads scene file \p path without checking its bundles (a `check` of the
/// scene reports each bundle itself); nullptr with the messages in
/// \p diagnostics when it cannot be read. Never throws.
std::shared_ptr<const Scene> loadSceneFile(const std::string& path, Diagnostics& diagnostics);

/// Loads scene file \p path (every bundle checked for admissibility) and
/// builds its bundle \p bundleName (the first when empty). False with the
/// messages in \p diagnostics; warnings go there on success too.
bool openScene(const std::string& path, const std::string& bundleName, Exploration* out,
               Diagnostics& diagnostics);

/// The same for a scene already loaded (another bundle, an edited one).
bool openBundle(std::shared_ptr<const Scene> scene, const BundleSpec& spec, Exploration* out,
                Diagnostics& diagnostics);

/// The scene file of session \p session read from \p sessionPath: a relative
/// path is taken from the session file's folder.
std::string sessionScenePath(const Session& session, const std::string& sessionPath);

/// Opens session \p session (read from \p sessionPath): loads its scene as it
/// is now, resolves its bundle (sessionBundle()), builds it and takes the
/// parameters and tree. A scene changed since the session was saved is a
/// warning; callers that ask the user check Session::sceneHash first.
/// \p bundleName, when given, explores that bundle of the scene instead.
bool openSession(const Session& session, const std::string& sessionPath, Exploration* out,
                 Diagnostics& diagnostics, const std::string& bundleName = {});

/// Reads session file \p path and opens it (see above).
bool openSessionFile(const std::string& path, Exploration* out, Diagnostics& diagnostics,
                     const std::string& bundleName = {});

/// Child indices "0/1/2" (from the root) into \p out; false on anything else.
bool parseChildPath(const std::string& text, std::vector<int>* out);

/// Walks \p explorer's tree from the root along child indices \p path,
/// expanding with \p params each node on the way that has no children yet
/// (\p onExpanded hears of each). Returns the node reached, or -1 with
/// \p error when an index names no child.
int expandAlong(Explorer& explorer, const std::vector<int>& path, const ExplorerParams& params,
                std::string* error,
                const std::function<void(int, const ExpansionResult&)>& onExpanded = {});

}  // namespace mex
