#include "kinematics/RobotModel.h"

#include "geometry/RigidTransform.h"

#include <cmath>
#include <functional>
#include <stdexcept>

namespace mex {

RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints)
    : name_(std::move(name)), links_(std::move(links)), joints_(std::move(joints)) {
    if (links_.empty())
        throw std::invalid_argument("robot '" + name_ + "' has no links");
    order();
}

RobotModel RobotModel::singleBody(const std::string& name, const Shape& shape) {
    Link link;
    link.name = name;
    link.visuals.push_back(shape);
    link.collisions.push_back(shape);
    return RobotModel(name, {link}, {});
}

void RobotModel::order() {
    const int n = static_cast<int>(links_.size());
    std::vector<std::vector<int>> children(n);
    std::vector<int> parentOf(n, -1);
    for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
        const Joint& J = joints_[j];
        if (J.parentLink < 0 || J.parentLink >= n || J.childLink < 0 || J.childLink >= n)
            throw std::invalid_argument("joint '" + J.name + "' names a link that does not exist");
        if (parentOf[J.childLink] >= 0)
            throw std::invalid_argument("link '" + links_[J.childLink].name +
                                        "' has two parent joints");
        parentOf[J.childLink] = j;
        children[J.parentLink].push_back(j);
    }
    if (parentOf[0] >= 0)
        throw std::invalid_argument("the first link of '" + name_ + "' must be the root");
    // Depth-first from the root: parents before children, chains contiguous.
    std::vector<Joint> ordered;
    std::vector<int> linkOrder{0};
    std::vector<bool> seen(n, false);
    seen[0] = true;
    std::function<void(int)> visit = [&](int link) {
        for (int j : children[link]) {
            Joint J = joints_[j];
            if (seen[J.childLink])
                throw std::invalid_argument("kinematic loop in '" + name_ + "'");
            seen[J.childLink] = true;
            ordered.push_back(J);
            linkOrder.push_back(J.childLink);
            visit(J.childLink);
        }
    };
    visit(0);
    for (int l = 0; l < n; ++l)
        if (!seen[l])
            throw std::invalid_argument("link '" + links_[l].name +
                                        "' is not connected to the root");
    // Renumber links in visiting order so that index order is tree order too.
    std::vector<int> newIndex(n);
    for (int i = 0; i < n; ++i)
        newIndex[linkOrder[i]] = i;
    std::vector<Link> links(n);
    for (int i = 0; i < n; ++i)
        links[newIndex[i]] = std::move(links_[i]);
    links_ = std::move(links);
    joints_ = std::move(ordered);
    active_.clear();
    for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
        Joint& J = joints_[j];
        J.parentLink = newIndex[J.parentLink];
        J.childLink = newIndex[J.childLink];
        links_[J.childLink].parentJoint = j;
        if (J.type == JointType::Fixed) {
            J.dofIndex = -1;
        } else {
            J.dofIndex = static_cast<int>(active_.size());
            active_.push_back(j);
        }
        if (J.type == JointType::Continuous) {
            J.lower = -M_PI;
            J.upper = M_PI;
        }
    }
    links_[0].parentJoint = -1;
}

bool RobotModel::allContinuous() const {
    for (int j : active_)
        if (joints_[j].type != JointType::Continuous)
            return false;
    return !active_.empty();
}

int RobotModel::linkIndex(const std::string& name) const {
    for (int i = 0; i < static_cast<int>(links_.size()); ++i)
        if (links_[i].name == name)
            return i;
    return -1;
}

const Shape* RobotModel::singleShape() const {
    if (links_.size() != 1 || links_[0].collisions.size() != 1)
        return nullptr;
    return &links_[0].collisions[0];
}

int RobotModel::tipLink() const {
    // Links are in depth-first order: follow the first child until a leaf.
    int link = 0;
    for (;;) {
        int next = -1;
        for (const Joint& J : joints_)
            if (J.parentLink == link) {
                next = J.childLink;
                break;
            }
        if (next < 0)
            return link;
        link = next;
    }
}

void RobotModel::linkPoses(const Eigen::Isometry3d& base, const double* q,
                           std::vector<Eigen::Isometry3d>& out) const {
    out.resize(links_.size());
    out[0] = base;
    for (const Joint& J : joints_) {
        Eigen::Isometry3d& T = out[J.childLink];
        composeRigid(out[J.parentLink], J.origin, T);
        if (J.dofIndex >= 0) {
            const double v = q[J.dofIndex];
            if (J.type == JointType::Prismatic)
                translateLocal(T, v * J.axis);
            else
                rotateLocal(T, J.axis, v);
        }
    }
}

RobotModel RobotModel::firstJoints(int k) const {
    std::vector<int> crossed(links_.size(), 0);
    std::vector<bool> keep(links_.size(), false);
    keep[0] = true;
    for (const Joint& J : joints_) {
        crossed[J.childLink] = crossed[J.parentLink] + (J.dofIndex >= 0 ? 1 : 0);
        // A joint is kept only if its actuated index is below k, so the
        // sub-model's joint vector is exactly the first k entries.
        const bool ok = keep[J.parentLink] && (J.dofIndex < 0 || J.dofIndex < k);
        keep[J.childLink] = ok;
    }
    std::vector<int> newIndex(links_.size(), -1);
    std::vector<Link> links;
    for (size_t i = 0; i < links_.size(); ++i)
        if (keep[i]) {
            newIndex[i] = static_cast<int>(links.size());
            links.push_back(links_[i]);
        }
    std::vector<Joint> joints;
    for (const Joint& J : joints_)
        if (keep[J.childLink]) {
            Joint c = J;
            c.parentLink = newIndex[J.parentLink];
            c.childLink = newIndex[J.childLink];
            joints.push_back(c);
        }
    return RobotModel(name_, std::move(links), std::move(joints));
}

bool RobotModel::adjacent(int a, int b) const {
    // Walk up through fixed joints: links welded together count as one body.
    auto rigidRoot = [&](int l) {
        while (links_[l].parentJoint >= 0 &&
               joints_[links_[l].parentJoint].type == JointType::Fixed)
            l = joints_[links_[l].parentJoint].parentLink;
        return l;
    };
    const int ra = rigidRoot(a), rb = rigidRoot(b);
    if (ra == rb)
        return true;
    auto parentBody = [&](int r) {
        const int j = links_[r].parentJoint;
        return j < 0 ? -1 : rigidRoot(joints_[j].parentLink);
    };
    return parentBody(ra) == rb || parentBody(rb) == ra;
}

}  // namespace mex
