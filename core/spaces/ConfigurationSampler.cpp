#include "spaces/ConfigurationSampler.h"

#include <algorithm>
#include <cmath>

namespace mex {

ConfigurationSampler::ConfigurationSampler(const Scene& scene, const Level& level) {
    for (const LevelComponent& c : level.components) {
        const auto& ws = scene.workspace;
        auto add = [&](double lo, double hi) {
            lower_.push_back(lo);
            upper_.push_back(hi);
            angle_.push_back(false);
        };
        switch (c.space.kind) {
            case SpaceKind::Line:
                add(0, 1);
                break;
            case SpaceKind::R2:
            case SpaceKind::SE2:
            case SpaceKind::SE2Rn:
                add(ws.min().x(), ws.max().x());
                add(ws.min().y(), ws.max().y());
                if (c.space.kind != SpaceKind::R2) {
                    add(-M_PI, M_PI);
                    angle_.back() = true;
                }
                break;
            case SpaceKind::R3:
            case SpaceKind::SE3:
            case SpaceKind::SE3Rn:
                for (int i = 0; i < 3; ++i)
                    add(ws.min()[i], ws.max()[i]);
                if (c.space.kind != SpaceKind::R3) {
                    quaternionAt_.push_back(static_cast<int>(lower_.size()));
                    for (int i = 0; i < 4; ++i)
                        add(-1, 1);
                }
                break;
            case SpaceKind::Rn:
            case SpaceKind::SO2n:
                break;
        }
        const RobotModel& m = *c.model;
        for (int j = 0; j < std::max(0, c.space.joints); ++j) {
            const Joint& J = m.joints()[m.activeJoints()[j]];
            if (c.space.kind == SpaceKind::SO2n) {
                add(-M_PI, M_PI);
                angle_.back() = true;
            } else
                add(J.lower, J.upper);
        }
    }
    inQuaternion_.assign(lower_.size(), false);
    for (int at : quaternionAt_)
        for (int i = 0; i < 4; ++i)
            inQuaternion_[at + i] = true;
}

void ConfigurationSampler::sample(Rng& rng, double* out) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (size_t i = 0; i < lower_.size(); ++i)
        out[i] = lower_[i] + u(rng) * (upper_[i] - lower_[i]);
    // Uniform rotations (Shoemake's method), stored as qx, qy, qz, qw.
    for (int at : quaternionAt_) {
        const double a = u(rng), b = 2 * M_PI * u(rng), c = 2 * M_PI * u(rng);
        const double s = std::sqrt(1 - a), t = std::sqrt(a);
        out[at + 0] = s * std::sin(b);
        out[at + 1] = s * std::cos(b);
        out[at + 2] = t * std::sin(c);
        out[at + 3] = t * std::cos(c);
    }
}

}  // namespace mex

namespace mex {

void ConfigurationSampler::normalize(double* x) const {
    for (int at : quaternionAt_) {
        double n = 0.0;
        for (int i = 0; i < 4; ++i)
            n += x[at + i] * x[at + i];
        n = std::sqrt(n);
        for (int i = 0; i < 4; ++i)
            x[at + i] = n > 1e-12 ? x[at + i] / n : (i == 3 ? 1.0 : 0.0);
    }
    for (size_t i = 0; i < lower_.size(); ++i) {
        if (inQuaternion_[i])
            continue;
        if (angle_[i])
            x[i] = std::remainder(x[i], 2 * M_PI);
        else
            x[i] = std::clamp(x[i], lower_[i], upper_[i]);
    }
}

}  // namespace mex
