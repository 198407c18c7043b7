// libFuzzer target: the scene loader must turn any bytes into a Scene or a
// LoadError, never a crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "bundle/FiberBundle.h"
#include "scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    mex::Diagnostics d;
    try {
        const mex::Scene scene = mex::loadSceneFromString(text, "fuzz.yaml", MEX_SCENES_DIR, d);
        for (const auto& b : scene.bundles)
            mex::FiberBundle::build(scene, b, d);
    } catch (const mex::LoadError&) {
    }
    return 0;
}
