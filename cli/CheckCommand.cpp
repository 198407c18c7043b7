// `motion-explorer-cli check SCENE [--path FILE]`
#include <cmath>
#include <iomanip>
#include <iostream>

#include "bundle/FiberBundle.h"
#include "cli/Commands.h"
#include "collision/CollisionChecker.h"
#include "exploration/Exploration.h"
#include "scene/OmplAppPath.h"
#include "spaces/LevelContext.h"

namespace mex::cli {

namespace {

/// Checks the path in \p file (OMPL.app's `.path` forms) on the full problem:
/// every state valid, every motion valid at the finer resolution that
/// certifies minima. Prints what it finds; false if the path is not free.
bool checkPath(const Scene& scene, const std::string& file) {
    Diagnostics d;
    const auto fb = FiberBundle::build(scene, scene.fullBundle(), d);
    if (!fb) {
        std::cerr << d.format();
        return false;
    }
    const Level& level = fb->levels().back();
    Path path;
    try {
        path = loadOmplAppPath(file, level.reals());
    } catch (const LoadError& e) {
        std::cerr << e.diagnostics().format();
        return false;
    }
    const LevelContext ctx(scene, level, scene.params.resolution);
    bool ok = true;
    for (std::size_t i = 0; i < path.size(); ++i) {
        // Files keep six digits: quaternions come back normalised, angles
        // wrapped. A real the sampler must move further is out of bounds.
        std::vector<double> x = path[i];
        ctx.sampler().normalize(x.data());
        for (std::size_t k = 0; k < x.size(); ++k)
            if (std::abs(std::remainder(x[k] - path[i][k], 2 * M_PI)) > 1e-3) {
                std::cerr << file << ": error: state " << i + 1 << " of " << path.size()
                          << ": number " << k + 1 << " lies outside the space's bounds\n";
                ok = false;
            }
        path[i] = x;
    }
    if (!ok)
        return false;
    std::cout << "path " << file << ": " << path.size() << " states, length " << ctx.length(path)
              << "\n";
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (ctx.isValid(path[i]))
            continue;
        const std::string why = ctx.checker().firstCollision(path[i].data());
        std::cerr << file << ": error: state " << i + 1 << " of " << path.size() << " is "
                  << (why.empty() ? "outside the bounds" : "in collision (" + why + ")") << "\n";
        ok = false;
    }
    for (std::size_t i = 0; ok && i + 1 < path.size(); ++i)
        if (!ctx.checkMotion(path[i], path[i + 1], ctx.fineSi())) {
            std::cerr << file << ": error: the motion from state " << i + 1 << " to " << i + 2
                      << " collides\n";
            ok = false;
        }
    std::cout << "path " << (ok ? "collision-free" : "NOT FREE") << "\n";
    return ok;
}

}  // namespace

int check(const std::vector<std::string>& args) {
    std::string scenePath, pathFile;
    bool usage = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--path") {
            if (i + 1 < args.size())
                pathFile = args[++i];
            else
                usage = true;
        } else if (scenePath.empty() && args[i].rfind("--", 0) != 0) {
            scenePath = args[i];
        } else {
            usage = true;
        }
    }
    if (usage || scenePath.empty()) {
        std::cerr << "usage: motion-explorer-cli check SCENE [--path FILE]\n";
        return 2;
    }
    Diagnostics diagnostics;
    const std::shared_ptr<const Scene> loaded = loadSceneFile(scenePath, diagnostics);
    std::cerr << diagnostics.format();
    if (!loaded)
        return 1;
    const Scene& scene = *loaded;
    std::cout << "scene: " << scene.name << " (" << scene.path << ")\n";
    std::cout << "robots:\n";
    for (const Robot& r : scene.robots)
        std::cout << "  " << std::left << std::setw(14) << r.name << " " << std::setw(10)
                  << r.space.name() << " dof " << r.space.dof() << ", " << r.model->links().size()
                  << " links" << (r.urdfPath.empty() ? "" : ", " + r.urdfPath) << "\n";
    std::cout << "obstacles: " << scene.obstacles.size() << "\n";
    bool ok = true;
    for (const BundleSpec& spec : scene.bundles) {
        Diagnostics d;
        auto fb = FiberBundle::build(scene, spec, d);
        std::cout << "bundle '" << spec.name << "':\n";
        if (!fb) {
            std::cerr << d.format();
            ok = false;
            continue;
        }
        for (const Level& level : fb->levels()) {
            CollisionChecker checker(scene, level);
            const std::string s = checker.firstCollision(level.start.data());
            const std::string g = checker.firstCollision(level.goal.data());
            std::cout << "  level " << level.index + 1 << ": dof " << level.dof() << "  "
                      << level.describe(scene) << "\n";
            if (level.index > 0) {
                std::cout << "    projection:";
                const Level& below = fb->levels()[level.index - 1];
                for (size_t i = 0; i < level.components.size(); ++i) {
                    const auto& c = level.components[i];
                    const auto* b = below.component(c.robot);
                    std::cout << " " << scene.robots[c.robot].name << " "
                              << fb->projections(level.index - 1)[i].describe(
                                     c.space, b ? &b->space : nullptr);
                }
                std::cout << "\n";
            }
            std::cout << "    start " << (s.empty() ? "free" : "IN COLLISION (" + s + ")")
                      << ", goal " << (g.empty() ? "free" : "IN COLLISION (" + g + ")") << "\n";
            if (!s.empty()) {
                std::cerr << scene.path << ": error: bundle '" << spec.name << "' level "
                          << level.index + 1 << ": start in collision: " << s << "\n";
                ok = false;
            }
            if (!g.empty()) {
                std::cerr << scene.path << ": error: bundle '" << spec.name << "' level "
                          << level.index + 1 << ": goal in collision: " << g << "\n";
                ok = false;
            }
        }
    }
    if (!pathFile.empty())
        ok = checkPath(scene, pathFile) && ok;
    std::cout << (ok ? "ok\n" : "FAILED\n");
    return ok ? 0 : 1;
}

}  // namespace mex::cli
