#pragma once
// Paths recorded in the test data files (tests/data/*.json, each with a
// note that says where its paths come from).

#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "TestUtil.h"
#include "spaces/Path.h"

namespace mex::test {

/// Path \p key of the test data file \p file (relative to the source tree).
inline Path recordedPath(const char* file, const char* key) {
    std::ifstream in(sourcePath(file));
    const nlohmann::json j = nlohmann::json::parse(in);
    Path p;
    for (const auto& w : j.at(key))
        p.push_back(w.get<std::vector<double>>());
    return p;
}

}  // namespace mex::test
