#pragma once
/// \file Session.h
/// Exploration sessions: everything needed to continue an exploration later
/// or elsewhere — the scene (path and content hash), the fiber bundle, the
/// parameters, the whole local-minima tree with every path, the selection and
/// the camera. Stored as JSON with a format version.

#include <string>
#include <vector>

#include "explorer/Explorer.h"
#include "scene/Diagnostics.h"

namespace mex {

/// A saved exploration.
struct Session {
    static constexpr int kVersion = 1;  ///< Format version written.
    int version = kVersion;
    std::string scenePath;  ///< Scene file, as given when saved.
    std::string sceneHash;  ///< FNV-1a 64 of the scene file's bytes, hex.
    std::string bundle;     ///< Bundle name.
    /// The bundle's levels as a scene file's `bundles:` section (one bundle),
    /// so that a bundle edited in the application but never saved into the
    /// scene file comes back as it was explored. Empty in older files: the
    /// scene's bundle named `bundle` is used then.
    std::string bundleYaml;
    ExplorerParams params;           ///< Parameters in use.
    std::vector<MinimumNode> nodes;  ///< The tree, root first (ids = indices).
    int selected = -1;               ///< Selected node, -1 for none.
    std::vector<double> camera;      ///< View: eye, centre, up (9 numbers), may be empty.
    /// What reading the file found worth telling but could live with (a
    /// parameter out of range, clamped). Not written.
    Diagnostics warnings;
};

/// Content hash of a file (FNV-1a 64, hex); empty if it cannot be read.
std::string fileHash(const std::string& path);

/// The session of \p explorer (scene path and hash from its scene).
Session sessionOf(const Explorer& explorer, int selected = -1, std::vector<double> camera = {});

/// How sessionBundle() found the bundle.
enum class SessionBundleSource {
    Scene,    ///< The scene's bundle of that name (the same levels).
    Session,  ///< The session's own levels (the scene has none such, or other levels).
};

/// The bundle \p session explores, resolved on \p scene (as loaded now from
/// Session::scenePath) into \p out: the session's own levels when it holds
/// them, else the scene's bundle of that name. False with the reasons in
/// \p diagnostics (naming \p sessionName) when neither gives an admissible
/// bundle (say a robot it names is gone from the scene).
bool sessionBundle(const Session& session, const Scene& scene, const std::string& sessionName,
                   BundleSpec* out, Diagnostics& diagnostics,
                   SessionBundleSource* source = nullptr);

/// JSON text of \p session.
std::string sessionToJson(const Session& session);

/// Parses a session; throws LoadError naming \p name, the line and column of a
/// syntax error, or the field at fault, for anything truncated, corrupted,
/// of a newer version or inconsistent (bad parents, levels, path sizes).
Session sessionFromJson(const std::string& text, const std::string& name);

/// Reads and parses the session file \p path (see sessionFromJson()).
Session loadSession(const std::string& path);

/// Writes \p session to \p path atomically; false with \p error on failure.
bool saveSession(const Session& session, const std::string& path, std::string* error);

}  // namespace mex
