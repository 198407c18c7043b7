#include "cli/Options.h"

#include <cmath>
#include <stdexcept>

namespace mex::cli {

Options::Options(const std::vector<std::string>& args, const std::set<std::string>& flags,
                 const std::set<std::string>& valued) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
            std::string name = a, value;
            if (const auto eq = a.find('='); eq != std::string::npos) {
                name = a.substr(0, eq);
                value = a.substr(eq + 1);
            } else if (valued.count(name)) {
                if (i + 1 >= args.size()) {
                    error_ = "option " + name + " needs a value\n";
                    return;
                }
                value = args[++i];
            }
            if (!flags.count(name) && !valued.count(name)) {
                error_ = "unknown option " + name + "\n";
                return;
            }
            given_.emplace_back(name, value);
        } else {
            positional_.push_back(a);
        }
    }
}

bool Options::has(const std::string& name) const {
    for (const auto& g : given_)
        if (g.first == name)
            return true;
    return false;
}

std::string Options::value(const std::string& name) const {
    std::string v;
    for (const auto& g : given_)
        if (g.first == name)
            v = g.second;
    return v;
}

bool Options::number(const std::string& name, double& out, double min) {
    if (!has(name))
        return true;
    try {
        size_t used = 0;
        const double v = std::stod(value(name), &used);
        if (used != value(name).size() || !std::isfinite(v) || v < min)
            throw std::invalid_argument(name);
        out = v;
        return true;
    } catch (const std::exception&) {
        error_ = "option " + name + " needs a number >= " + std::to_string(min) + ", got '" +
                 value(name) + "'\n";
        return false;
    }
}

bool Options::integer(const std::string& name, int& out, int min) {
    if (!has(name))
        return true;
    try {
        size_t used = 0;
        const long v = std::stol(value(name), &used);
        if (used != value(name).size() || v < min || v > 1000000000L)
            throw std::invalid_argument(name);
        out = static_cast<int>(v);
        return true;
    } catch (const std::exception&) {
        error_ = "option " + name + " needs a whole number >= " + std::to_string(min) + ", got '" +
                 value(name) + "'\n";
        return false;
    }
}

bool Options::unsignedInteger(const std::string& name, unsigned& out) {
    int v = 0;
    if (!has(name))
        return true;
    if (!integer(name, v, 0))
        return false;
    out = static_cast<unsigned>(v);
    return true;
}

}  // namespace mex::cli
