#include "bench/ReferenceTimes.h"

#include <vector>

namespace mex {

namespace {

struct Row {
    const char* scene;
    const char* bundle;
    std::vector<double> paper;  ///< Per level; empty: the paper gives no time.
    std::vector<double> peer;   ///< Per level; -1: not measured; empty: none.
    /// Levels whose peer value is a lower bound (runs not finished in time).
    std::vector<int> peerAtLeast;
};

// The paper's table, and the peer figures measured when issue #15 was filed
// (the paper's code on our scene geometry with analytic disk checks, median
// of 10 seeds, this machine). The tee's full level: only 2 and 4 of 10 peer
// runs finished within 60 s, so its median is above 60 s.
const std::vector<Row>& rows() {
    static const std::vector<Row> r = {
        {"crossing_disks", "full", {0.47}, {0.51}, {}},
        {"bhattacharya_square", "disks12", {2.65, 6.15}, {1.55, 13.2}, {}},
        {"solovey_tee", "123", {0.21, 0.30, 3.07}, {0.20, 0.20, 60.0}, {2}},
        {"solovey_tee", "321", {0.22, 0.43, 25.72}, {0.20, 0.20, 60.0}, {2}},
        {"drones_tree", "spheres", {5.5, 2.05, 0.19}, {}, {}},
        {"two_arm_torso", "full", {13.64}, {}, {}},
        {"manipulators_crossing", "bases", {0.57, 2.38}, {}, {}},
        {"drone_manipulators", "arms-first", {8.96, 2.15, 26.36}, {}, {}},
    };
    return r;
}

}  // namespace

ReferenceTime referenceTime(const std::string& sceneStem, const std::string& bundle, int level) {
    ReferenceTime t;
    if (level < 0)
        return t;
    const size_t l = static_cast<size_t>(level);
    for (const Row& r : rows()) {
        if (sceneStem != r.scene || bundle != r.bundle)
            continue;
        if (l < r.paper.size())
            t.paper = r.paper[l];
        if (l < r.peer.size())
            t.peer = r.peer[l];
        for (int k : r.peerAtLeast)
            t.peerAtLeast = t.peerAtLeast || k == level;
    }
    return t;
}

const char* referenceTimesSource() {
    return "paper: the paper's table (WAFR 2020, 4-core 2.5 GHz laptop); peer: the paper's code "
           "on these scenes on this project's 2-core machine, median time to first minimum of "
           "10 seeds (issue #15), '>' where most runs did not finish in that time";
}

}  // namespace mex
