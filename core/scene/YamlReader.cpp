#include "scene/YamlReader.h"

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

namespace mex {

YamlReader::YamlReader(std::string file, std::string baseDir, Diagnostics& diagnostics)
    : file_(std::move(file)), baseDir_(std::move(baseDir)), d_(diagnostics) {}

SourceLocation YamlReader::at(const YAML::Node& n) const {
    if (!n.IsDefined())
        return {file_, 0, 0};
    const YAML::Mark m = n.Mark();
    if (m.line < 0)
        return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
}

void YamlReader::error(const YAML::Node& n, const std::string& message) {
    d_.error(at(n), message);
}

void YamlReader::warning(const YAML::Node& n, const std::string& message) {
    d_.warning(at(n), message);
}

bool YamlReader::failed() const {
    return d_.hasErrors();
}

bool YamlReader::checkMap(const YAML::Node& n, const std::string& what,
                          const std::set<std::string>& allowed) {
    if (!n.IsMap()) {
        error(n, what + " must be a map");
        return false;
    }
    for (const auto& kv : n) {
        const std::string key = kv.first.Scalar();
        if (!allowed.count(key)) {
            std::string list;
            for (const auto& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            error(kv.first,
                  "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")");
        }
    }
    return true;
}

bool YamlReader::number(const YAML::Node& n, const std::string& field, double& out) {
    if (!n.IsScalar()) {
        error(n, "'" + field + "' must be a number");
        return false;
    }
    try {
        out = n.as<double>();
    } catch (const YAML::Exception&) {
        error(n, "'" + field + "' must be a number, got '" + n.Scalar() + "'");
        return false;
    }
    if (!std::isfinite(out)) {
        error(n, "'" + field + "' must be finite");
        return false;
    }
    return true;
}

bool YamlReader::positive(const YAML::Node& n, const std::string& field, double& out) {
    if (!number(n, field, out))
        return false;
    if (out <= 0.0) {
        error(n, "'" + field + "' must be positive, got " + n.Scalar());
        return false;
    }
    return true;
}

bool YamlReader::integer(const YAML::Node& n, const std::string& field, long& out) {
    double v = 0;
    if (!number(n, field, v))
        return false;
    if (v != std::floor(v)) {
        error(n, "'" + field + "' must be a whole number, got " + n.Scalar());
        return false;
    }
    out = static_cast<long>(v);
    return true;
}

bool YamlReader::string(const YAML::Node& n, const std::string& field, std::string& out) {
    if (!n.IsScalar() || n.Scalar().empty()) {
        error(n, "'" + field + "' must be a non-empty string");
        return false;
    }
    out = n.Scalar();
    return true;
}

bool YamlReader::vector(const YAML::Node& n, const std::string& field, std::vector<double>& out,
                        const std::vector<size_t>& lengths) {
    if (!n.IsSequence()) {
        error(n, "'" + field + "' must be a list of numbers");
        return false;
    }
    out.clear();
    bool ok = true;
    for (const auto& e : n) {
        double v = 0;
        // Every entry is read, not just up to the first bad one, so each is reported.
        ok = number(e, field, v) && ok;
        out.push_back(v);
    }
    if (!ok)
        return false;
    if (!lengths.empty()) {
        bool match = false;
        std::string want;
        for (size_t l : lengths) {
            match = match || out.size() == l;
            want += (want.empty() ? "" : " or ") + std::to_string(l);
        }
        if (!match) {
            error(n, "'" + field + "' must have " + want + " numbers, got " +
                         std::to_string(out.size()));
            return false;
        }
    }
    return true;
}

std::string YamlReader::resolve(const std::string& path) const {
    const fs::path p(path);
    return p.is_absolute() ? path : (fs::path(baseDir_) / p).lexically_normal().string();
}

}  // namespace mex
