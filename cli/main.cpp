// motion-explorer-cli: the headless front end of the explorer core.
#include <ompl/util/Console.h>

#include <iostream>
#include <string>
#include <vector>

#include "cli/Commands.h"

namespace {

void usage(std::ostream& out) {
    out << "usage: motion-explorer-cli COMMAND [ARGS]\n"
           "\n"
           "commands:\n"
           "  check SCENE     load a scene, list robots and fiber bundles, check start and goal;\n"
           "                  --path FILE also checks an OMPL.app solution path on the full "
           "problem\n"
           "                  (SCENE: our YAML or an OMPL.app problem, .cfg)\n"
           "  explore SCENE   expand local minima (see explore --help)\n"
           "  suggest SCENE   propose fiber-bundle sequences, ranked by trial explorations\n"
           "  bench [SCENE]   compare the explorer with OMPL restarts; --collision SCENE for "
           "checks/s\n"
           "\n"
           "options:\n"
           "  --help          show this help\n"
           "  --version       show the version\n";
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        usage(std::cerr);
        return 2;
    }
    // OMPL's planners narrate every run; keep warnings and errors only.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string cmd = args.front();
    args.erase(args.begin());
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        usage(std::cout);
        return 0;
    }
    if (cmd == "--version") {
        std::cout << "motion-explorer-cli " << MEX_VERSION << "\n";
        return 0;
    }
    if (cmd == "check")
        return mex::cli::check(args);
    if (cmd == "suggest")
        return mex::cli::suggest(args);
    if (cmd == "explore")
        return mex::cli::explore(args);
    if (cmd == "bench")
        return mex::cli::bench(args);
    std::cerr << "motion-explorer-cli: unknown command '" << cmd << "'\n";
    usage(std::cerr);
    return 2;
}
