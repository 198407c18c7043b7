// motion-explorer-cli: the headless front end of the explorer core.
#include <iostream>
#include <string>
#include <vector>

#include "cli/Commands.h"

namespace {

void usage(std::ostream& out) {
    out << "usage: motion-explorer-cli COMMAND [ARGS]\n"
           "\n"
           "commands:\n"
           "  check SCENE     load a scene, list robots and fiber bundles, check start and goal\n"
           "  explore SCENE   expand local minima (see explore --help)\n"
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
    if (cmd == "check") return mex::cli::check(args);
    if (cmd == "explore") return mex::cli::explore(args);
    std::cerr << "motion-explorer-cli: unknown command '" << cmd << "'\n";
    usage(std::cerr);
    return 2;
}
