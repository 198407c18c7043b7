#include "scene/SpaceSpec.h"

#include <cctype>

namespace mex {

namespace {

/// Parses a non-empty run of digits; -1 on failure.
int parseCount(const std::string& s) {
    if (s.empty() || s.size() > 3)
        return -1;
    for (char c : s)
        if (!std::isdigit(static_cast<unsigned char>(c)))
            return -1;
    return std::stoi(s);
}

}  // namespace

std::optional<SpaceSpec> SpaceSpec::parse(const std::string& n) {
    if (n == "R1-line")
        return SpaceSpec{SpaceKind::Line, 0};
    if (n == "R2")
        return SpaceSpec{SpaceKind::R2, 0};
    if (n == "R3")
        return SpaceSpec{SpaceKind::R3, 0};
    if (n == "SE2")
        return SpaceSpec{SpaceKind::SE2, 0};
    if (n == "SE3")
        return SpaceSpec{SpaceKind::SE3, 0};
    if (n == "Rn")
        return SpaceSpec{SpaceKind::Rn, -1};
    if (n == "SO2^n")
        return SpaceSpec{SpaceKind::SO2n, -1};
    if (n == "SE2xRn")
        return SpaceSpec{SpaceKind::SE2Rn, -1};
    if (n == "SE3xRn")
        return SpaceSpec{SpaceKind::SE3Rn, -1};
    auto counted = [&](const std::string& prefix, SpaceKind kind) -> std::optional<SpaceSpec> {
        if (n.compare(0, prefix.size(), prefix) != 0)
            return std::nullopt;
        const int k = parseCount(n.substr(prefix.size()));
        if (k < 1)
            return std::nullopt;
        return SpaceSpec{kind, k};
    };
    if (auto s = counted("SE2xR", SpaceKind::SE2Rn))
        return s;
    if (auto s = counted("SE3xR", SpaceKind::SE3Rn))
        return s;
    if (auto s = counted("SO2^", SpaceKind::SO2n))
        return s;
    if (auto s = counted("R", SpaceKind::Rn)) {
        // R2 and R3 are positions (handled above); R1 is a one-joint chain.
        return s;
    }
    return std::nullopt;
}

std::string SpaceSpec::name() const {
    const std::string j = joints < 0 ? std::string("n") : std::to_string(joints);
    switch (kind) {
        case SpaceKind::Line:
            return "R1-line";
        case SpaceKind::R2:
            return "R2";
        case SpaceKind::R3:
            return "R3";
        case SpaceKind::SE2:
            return "SE2";
        case SpaceKind::SE3:
            return "SE3";
        case SpaceKind::Rn:
            return "R" + j;
        case SpaceKind::SO2n:
            return "SO2^" + j;
        case SpaceKind::SE2Rn:
            return "SE2xR" + j;
        case SpaceKind::SE3Rn:
            return "SE3xR" + j;
    }
    return "?";
}

int SpaceSpec::baseReals() const {
    switch (kind) {
        case SpaceKind::Line:
            return 1;
        case SpaceKind::R2:
            return 2;
        case SpaceKind::R3:
            return 3;
        case SpaceKind::SE2:
        case SpaceKind::SE2Rn:
            return 3;
        case SpaceKind::SE3:
        case SpaceKind::SE3Rn:
            return 7;
        case SpaceKind::Rn:
        case SpaceKind::SO2n:
            return 0;
    }
    return 0;
}

std::vector<std::pair<int, int>> SpaceSpec::parts() const {
    const bool rotates = kind == SpaceKind::SE2 || kind == SpaceKind::SE2Rn ||
                         kind == SpaceKind::SE3 || kind == SpaceKind::SE3Rn;
    const int base = baseReals();
    const int position = kind == SpaceKind::SE2 || kind == SpaceKind::SE2Rn   ? 2
                         : kind == SpaceKind::SE3 || kind == SpaceKind::SE3Rn ? 3
                                                                              : base;
    std::vector<std::pair<int, int>> out;
    if (position > 0)
        out.emplace_back(0, position);
    if (rotates)
        out.emplace_back(position, base);
    if (joints > 0)
        out.emplace_back(base, base + joints);
    return out;
}

int SpaceSpec::reals() const {
    return baseReals() + (joints > 0 ? joints : 0);
}

int SpaceSpec::dof() const {
    const bool se3 = kind == SpaceKind::SE3 || kind == SpaceKind::SE3Rn;
    return reals() - (se3 ? 1 : 0);
}

bool SpaceSpec::hasMovingBase() const {
    return baseReals() > 0;
}

Eigen::Isometry3d basePose(const SpaceSpec& space, const double* x,
                           const Eigen::Isometry3d& fixedBase, const Eigen::Vector3d& lineFrom,
                           const Eigen::Vector3d& lineTo) {
    Eigen::Isometry3d T = fixedBase;
    switch (space.kind) {
        case SpaceKind::Line:
            T.translation() = lineFrom + x[0] * (lineTo - lineFrom);
            break;
        case SpaceKind::R2:
            T.translation().x() = x[0];
            T.translation().y() = x[1];
            break;
        case SpaceKind::R3:
            T.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
            break;
        case SpaceKind::SE2:
        case SpaceKind::SE2Rn: {
            Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
            P.translation() = Eigen::Vector3d(x[0], x[1], fixedBase.translation().z());
            P.linear() = Eigen::AngleAxisd(x[2], Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                         fixedBase.linear();
            T = P;
            break;
        }
        case SpaceKind::SE3:
        case SpaceKind::SE3Rn: {
            Eigen::Quaterniond q(x[6], x[3], x[4], x[5]);
            if (q.norm() < 1e-12)
                q = Eigen::Quaterniond::Identity();
            T = Eigen::Isometry3d::Identity();
            T.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
            T.linear() = q.normalized().toRotationMatrix();
            break;
        }
        case SpaceKind::Rn:
        case SpaceKind::SO2n:
            break;
    }
    return T;
}

}  // namespace mex
