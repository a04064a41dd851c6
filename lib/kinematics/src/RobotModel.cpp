// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/RobotModel.hpp"

#include <cmath>

namespace kestrel::kinematics {

    namespace {
        int axis_code_of(const Eigen::Vector3d& axis) {
            // unit coordinate axes get a fast rotation path in forward kinematics
            for (int k = 0; k < 3; ++k) {
                if (axis == Eigen::Vector3d::Unit(k)) {
                    return k;
                }
                if (axis == -Eigen::Vector3d::Unit(k)) {
                    return k + 3;
                }
            }
            return -1;
        }
    }  // namespace

    RobotModel::RobotModel(std::string name, std::vector<Link> links, std::string source)
        : name_(std::move(name)), links_(std::move(links)), source_(std::move(source)) {
        if (links_.empty()) {
            throw ModelError(source_ + ": robot '" + name_ + "' has no links");
        }
        // parents must precede children so one forward sweep visits every parent first
        for (std::size_t i = 0; i < links_.size(); ++i) {
            Link& l = links_[i];
            l.children.clear();
            if (i == 0 && l.parent != -1) {
                throw ModelError(source_ + ": link '" + l.name + "' is stored first but has a parent");
            }
            if (i > 0 && (l.parent < 0 || l.parent >= static_cast<int>(i))) {
                throw ModelError(source_ + ": link '" + l.name + "' must come after its parent");
            }
        }
        for (std::size_t i = 1; i < links_.size(); ++i) {
            links_[static_cast<std::size_t>(links_[i].parent)].children.push_back(static_cast<int>(i));
        }

        // coordinates in link order; each dof remembers the previous dof towards the root
        std::vector<int> last_dof(links_.size(), -1);
        for (std::size_t i = 0; i < links_.size(); ++i) {
            Link& l  = links_[i];
            int prev = l.parent >= 0 ? last_dof[static_cast<std::size_t>(l.parent)] : -1;
            switch (l.joint_type) {
                case JointType::FIXED:
                    l.nq = 0;
                    l.nv = 0;
                    break;
                case JointType::REVOLUTE:
                case JointType::CONTINUOUS:
                case JointType::PRISMATIC:
                    l.nq = 1;
                    l.nv = 1;
                    break;
                case JointType::FLOATING:
                    l.nq = 7;
                    l.nv = 6;
                    break;
            }
            if (l.joint_type != JointType::FIXED && l.joint_type != JointType::FLOATING) {
                const double n = l.axis.norm();
                if (!(n > 1e-12) || !std::isfinite(n)) {
                    throw ModelError(source_ + ": joint '" + l.joint_name + "': axis must be a non-zero vector");
                }
                l.axis /= n;
            }
            l.axis_code = axis_code_of(l.axis);
            l.q_index   = l.nq > 0 ? n_q_ : -1;
            l.v_index   = l.nv > 0 ? n_v_ : -1;
            for (int k = 0; k < l.nv; ++k) {
                dof_link_.push_back(static_cast<int>(i));
                dof_parent_.push_back(prev);
                prev = n_v_ + k;
            }
            n_q_ += l.nq;
            n_v_ += l.nv;
            last_dof[i] = prev;
            total_mass_ += l.mass;
        }
    }

    std::optional<int> RobotModel::find_link(std::string_view link_name) const {
        for (std::size_t i = 0; i < links_.size(); ++i) {
            if (links_[i].name == link_name) {
                return static_cast<int>(i);
            }
        }
        return std::nullopt;
    }

    int RobotModel::link_index(std::string_view link_name) const {
        if (auto i = find_link(link_name)) {
            return *i;
        }
        throw ModelError(source_ + ": robot '" + name_ + "' has no link '" + std::string(link_name) + "'");
    }

    std::optional<int> RobotModel::find_joint_link(std::string_view joint_name) const {
        for (std::size_t i = 1; i < links_.size(); ++i) {
            if (links_[i].joint_name == joint_name) {
                return static_cast<int>(i);
            }
        }
        return std::nullopt;
    }

    int RobotModel::joint_link(std::string_view joint_name) const {
        if (auto i = find_joint_link(joint_name)) {
            return *i;
        }
        throw ModelError(source_ + ": robot '" + name_ + "' has no joint '" + std::string(joint_name) + "'");
    }

    int RobotModel::q_index(std::string_view joint_name) const {
        const Link& l = links_[static_cast<std::size_t>(joint_link(joint_name))];
        if (l.nq == 0) {
            throw ModelError(source_ + ": joint '" + std::string(joint_name) + "' is fixed and has no coordinate");
        }
        return l.q_index;
    }

    std::vector<std::string> RobotModel::joint_names() const {
        std::vector<std::string> names;
        for (const Link& l : links_) {
            if (l.nq > 0) {
                names.push_back(l.joint_name);
            }
        }
        return names;
    }

    Eigen::VectorXd RobotModel::neutral_configuration() const {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(n_q_);
        for (const Link& l : links_) {
            if (l.joint_type == JointType::FLOATING) {
                q[l.q_index + 3] = 1.0;
            }
        }
        return q;
    }

    Eigen::VectorXd RobotModel::lower_limits() const {
        Eigen::VectorXd lo = Eigen::VectorXd::Constant(n_q_, -std::numeric_limits<double>::infinity());
        for (const Link& l : links_) {
            if (l.nq == 1) {
                lo[l.q_index] = l.limits.lower;
            }
        }
        return lo;
    }

    Eigen::VectorXd RobotModel::upper_limits() const {
        Eigen::VectorXd hi = Eigen::VectorXd::Constant(n_q_, std::numeric_limits<double>::infinity());
        for (const Link& l : links_) {
            if (l.nq == 1) {
                hi[l.q_index] = l.limits.upper;
            }
        }
        return hi;
    }

    bool RobotModel::is_ancestor(int ancestor, int link_id) const {
        for (int i = link_id; i >= 0; i = links_[static_cast<std::size_t>(i)].parent) {
            if (i == ancestor) {
                return true;
            }
        }
        return false;
    }

}  // namespace kestrel::kinematics
