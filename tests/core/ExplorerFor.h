#pragma once
// An explorer of a shipped scene, for the tests that explore one.

#include <QtTest>

#include <functional>
#include <memory>
#include <string>

#include "TestUtil.h"
#include "explorer/Explorer.h"
#include "scene/SceneLoader.h"

namespace mex::test {

/// An explorer of bundle \p bundle (the default when empty) of the scene
/// file \p rel (relative to the source tree), with the scene's parameters,
/// \p seed, and \p adjust applied to them; fails the test run if the scene
/// or the bundle does not load.
inline std::unique_ptr<Explorer> explorerFor(
    const std::string& rel, const std::string& bundle, unsigned seed,
    const std::function<void(ExplorerParams&)>& adjust = {}) {
    Diagnostics d;
    auto scene = std::make_shared<Scene>(loadScene(sourcePath(rel), d));
    const BundleSpec* spec = scene->bundle(bundle);
    auto fb = spec ? FiberBundle::build(*scene, *spec, d) : nullptr;
    if (!fb)
        qFatal("%s: %s", rel.c_str(), d.format().c_str());
    ExplorerParams p = scene->params;
    p.seed = seed;
    if (adjust)
        adjust(p);
    return std::make_unique<Explorer>(scene, fb, p);
}

}  // namespace mex::test
