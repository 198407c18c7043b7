// `motion-explorer-cli check SCENE`
#include <iomanip>
#include <iostream>

#include "bundle/FiberBundle.h"
#include "cli/Commands.h"
#include "collision/CollisionChecker.h"
#include "exploration/Exploration.h"

namespace mex::cli {

int check(const std::vector<std::string>& args) {
    if (args.size() != 1) {
        std::cerr << "usage: motion-explorer-cli check SCENE\n";
        return 2;
    }
    Diagnostics diagnostics;
    const std::shared_ptr<const Scene> loaded = loadSceneFile(args[0], diagnostics);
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
    std::cout << (ok ? "ok\n" : "FAILED\n");
    return ok ? 0 : 1;
}

}  // namespace mex::cli
