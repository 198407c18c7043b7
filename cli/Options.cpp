#include "cli/Options.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "params/ParameterTable.h"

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

bool Options::parameters(ExplorerParams& params) {
    for (const ParameterSpec& spec : parameterTable()) {
        if (!has(spec.flag))
            continue;
        const std::string text = value(spec.flag);
        double v = 0;
        bool read = true;
        if (spec.type == ParameterSpec::Type::Flag) {
            read = text == "on" || text == "off" || text == "true" || text == "false" ||
                   text == "1" || text == "0";
            v = text == "on" || text == "true" || text == "1" ? 1.0 : 0.0;
        } else {
            try {
                size_t used = 0;
                v = std::stod(text, &used);
                read = used == text.size();
            } catch (const std::exception&) {
                read = false;
            }
        }
        const std::string why = read ? spec.check(v, spec.flag) : std::string();
        if (!read || !why.empty()) {
            error_ = "option " + std::string(spec.flag) + " needs " +
                     (spec.type == ParameterSpec::Type::Flag      ? "on or off"
                      : spec.type == ParameterSpec::Type::Integer ? "a whole number"
                                                                  : "a number") +
                     " from " + spec.range() + ", got '" + text + "'\n";
            return false;
        }
        spec.set(params, v);
    }
    return true;
}

std::set<std::string> Options::parameterFlags() {
    std::set<std::string> flags;
    for (const ParameterSpec& spec : parameterTable())
        flags.insert(spec.flag);
    return flags;
}

std::string Options::parameterHelp() {
    std::string help;
    for (const ParameterSpec& spec : parameterTable()) {
        std::string line = std::string("  ") + spec.flag + " " +
                           (spec.type == ParameterSpec::Type::Flag ? "on|off" : "V");
        line.resize(std::max<size_t>(line.size() + 1, 24), ' ');
        help += line + spec.doc + " (" + spec.range() +
                (*spec.unit ? std::string(" ") + spec.unit : "") + "; default " +
                spec.format(spec.defaultValue()) + "; scene key '" + spec.key + "')\n";
    }
    return help;
}

}  // namespace mex::cli
