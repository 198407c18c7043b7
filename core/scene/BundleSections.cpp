#include "scene/BundleSections.h"

#include <cmath>

namespace mex {

void BundleSections::bundle(const YAML::Node& n) {
    if (!r_.checkMap(n, "bundle", {"name", "levels", "expected", "samples"}))
        return;
    BundleSpec b;
    b.where = r_.at(n);
    if (!n["name"] || !r_.string(n["name"], "name", b.name)) {
        if (!n["name"])
            r_.error(n, "bundle needs a 'name'");
        return;
    }
    for (const auto& other : s_.bundles)
        if (other.name == b.name) {
            r_.error(n["name"], "duplicate bundle name '" + b.name + "'");
            return;
        }
    if (!n["levels"] || !n["levels"].IsSequence()) {
        r_.error(n["levels"] ? n["levels"] : n, "bundle '" + b.name + "' needs a list 'levels'");
        return;
    }
    int index = 0;
    for (const auto& ln : n["levels"]) {
        ++index;
        LevelSpec level;
        level.where = r_.at(ln);
        const std::string what = "level " + std::to_string(index) + " of bundle '" + b.name + "'";
        if (!ln.IsSequence() || ln.size() == 0) {
            r_.error(ln, what + " must be a non-empty list of robots");
            return;
        }
        for (const auto& cn : ln)
            if (!component(cn, what, level))
                return;
        b.levels.push_back(level);
    }
    // The full problem closes every sequence; users list only the simplifications.
    const BundleSpec full = s_.fullBundle();
    if (b.levels.empty() || !sameAsFull(b.levels.back()))
        b.levels.push_back(full.levels.front());
    if (n["expected"] &&
        !wholeNumbers(n["expected"], "expected", "minima", b.levels.size(), 0, b.expected))
        return;
    if (n["samples"] &&
        !wholeNumbers(n["samples"], "samples", "samples", b.levels.size(), 1, b.samples))
        return;
    s_.bundles.push_back(std::move(b));
}

bool BundleSections::wholeNumbers(const YAML::Node& n, const std::string& field,
                                  const std::string& what, size_t levels, int least,
                                  std::vector<int>& out) {
    std::vector<double> values;
    if (!r_.vector(n, field, values, {levels}))
        return false;
    for (double v : values) {
        if (v < least || v != std::floor(v) || v > 1e9) {
            r_.error(n, "'" + field + "' holds whole numbers of " + what + " per level" +
                            (least > 0 ? ", each at least " + std::to_string(least) : ""));
            return false;
        }
        out.push_back(static_cast<int>(v));
    }
    return true;
}

bool BundleSections::sameAsFull(const LevelSpec& l) const {
    if (l.components.size() != s_.robots.size())
        return false;
    for (const auto& c : l.components)
        if (c.geometry.kind != GeometrySpec::Kind::Full || c.space != s_.robots[c.robot].space)
            return false;
    return true;
}

bool BundleSections::component(const YAML::Node& cn, const std::string& what, LevelSpec& level) {
    ComponentSpec c;
    c.where = r_.at(cn);
    // Never assign one YAML::Node to another: yaml-cpp's operator= rewrites
    // the referenced node in place.
    if (!cn.IsScalar()) {
        if (!r_.checkMap(cn, "component of " + what, {"robot", "geometry", "space"}))
            return false;
        if (!cn["robot"]) {
            r_.error(cn, "component of " + what + " needs a 'robot'");
            return false;
        }
    }
    const YAML::Node nameNode = cn.IsScalar() ? cn : cn["robot"];
    std::string robotName;
    if (!r_.string(nameNode, "robot", robotName))
        return false;
    c.robot = s_.robotIndex(robotName);
    if (c.robot < 0) {
        r_.error(nameNode, what + " names robot '" + robotName + "', which does not exist");
        return false;
    }
    for (const auto& other : level.components)
        if (other.robot == c.robot) {
            r_.error(nameNode, what + " names robot '" + robotName + "' twice");
            return false;
        }
    const Robot& rb = s_.robots[c.robot];
    c.space = rb.space;
    if (cn.IsMap() && cn["geometry"] && !geometry(cn["geometry"], what, c))
        return false;
    if (cn.IsMap() && cn["space"]) {
        auto sp = SpaceSpec::parse(cn["space"].Scalar());
        if (!sp) {
            r_.error(cn["space"], what + ": unknown space '" + cn["space"].Scalar() + "'");
            return false;
        }
        if (sp->joints < 0)
            sp->joints =
                c.geometry.kind == GeometrySpec::Kind::Links ? c.geometry.links : rb.model->dof();
        if ((sp->kind == SpaceKind::R2 || sp->kind == SpaceKind::R3) &&
            rb.space.kind == SpaceKind::Rn)
            sp = SpaceSpec{SpaceKind::Rn, sp->reals()};  // joints of a chain, not a position
        c.space = *sp;
    } else if (c.geometry.kind != GeometrySpec::Kind::Full) {
        r_.error(cn, what + ": robot '" + robotName + "' with reduced geometry needs a 'space'");
        return false;
    }
    // Keep the components in robot order so every level lays out its state alike.
    auto pos = level.components.begin();
    while (pos != level.components.end() && pos->robot < c.robot)
        ++pos;
    level.components.insert(pos, c);
    return true;
}

bool BundleSections::geometry(const YAML::Node& g, const std::string& what, ComponentSpec& c) {
    if (g.IsScalar()) {
        const std::string k = g.Scalar();
        if (k == "full")
            c.geometry.kind = GeometrySpec::Kind::Full;
        else if (k == "sphere")
            c.geometry.kind = GeometrySpec::Kind::Sphere;
        else {
            r_.error(g, what + ": unknown geometry '" + k +
                            "' (expected full, sphere, {sphere: R} or {links: K})");
            return false;
        }
        return true;
    }
    if (!r_.checkMap(g, "geometry of " + what, {"sphere", "links"}))
        return false;
    if (g["sphere"]) {
        c.geometry.kind = GeometrySpec::Kind::Sphere;
        return r_.positive(g["sphere"], "sphere", c.geometry.radius);
    }
    if (g["links"]) {
        long k = 0;
        if (!r_.integer(g["links"], "links", k))
            return false;
        if (k < 0) {
            r_.error(g["links"], "'links' must not be negative");
            return false;
        }
        c.geometry.kind = GeometrySpec::Kind::Links;
        c.geometry.links = static_cast<int>(k);
        return true;
    }
    r_.error(g, what + ": geometry map needs 'sphere' or 'links'");
    return false;
}

}  // namespace mex
