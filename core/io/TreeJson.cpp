#include "io/TreeJson.h"

#include "params/ParameterTable.h"

namespace mex {

using nlohmann::json;

json parametersToJson(const ExplorerParams& params) {
    json j = json::object();
    for (const ParameterSpec& spec : parameterTable()) {
        const double v = spec.get(params);
        switch (spec.type) {
            case ParameterSpec::Type::Flag:
                j[spec.jsonKey] = v != 0.0;
                break;
            case ParameterSpec::Type::Integer:
                j[spec.jsonKey] = static_cast<long long>(v);
                break;
            case ParameterSpec::Type::Real:
                j[spec.jsonKey] = v;
                break;
        }
    }
    return j;
}

ExplorerParams parametersFromJson(const json& j, const SourceLocation& where,
                                  Diagnostics& warnings) {
    ExplorerParams params;
    for (const ParameterSpec& spec : parameterTable()) {
        if (!j.contains(spec.jsonKey))
            continue;
        const json& v = j.at(spec.jsonKey);
        const double value =
            spec.type == ParameterSpec::Type::Flag ? (v.get<bool>() ? 1.0 : 0.0) : v.get<double>();
        const std::string field = std::string("parameters.") + spec.jsonKey;
        const std::string why = spec.check(value, field);
        double kept = value;
        if (!why.empty()) {
            kept = spec.clamp(value);
            warnings.warning(where, why + "; using " + spec.format(kept));
        }
        spec.set(params, kept);
    }
    return params;
}

json nodeToJson(const MinimumNode& n) {
    json j = {{"id", n.id},
              {"parent", n.parent},
              {"level", n.level},
              {"cost", n.cost},
              {"time_found", n.timeFound},
              {"samples_when_found", n.samplesWhenFound},
              {"children", n.children},
              {"expansions", n.expansions},
              {"waypoints", n.path}};
    if (n.cycling)
        j["cycling"] = true;
    if (n.joined >= 0)
        j["joined"] = n.joined;
    return j;
}

}  // namespace mex
