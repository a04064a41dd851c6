// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/LegIk.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"

namespace kestrel::kinematics {

    namespace {

        double wrap(double a) {
            return std::remainder(a, 2.0 * std::numbers::pi);
        }

        /// angle of an x-z plane vector as a pitch rotation sees it: rot_y(t) adds t to atan2(x, z)
        double pitch_angle(const Eigen::Vector3d& v) {
            return std::atan2(v.x(), v.z());
        }

        Eigen::Matrix3d rot_x(double a) {
            return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
        }
        Eigen::Matrix3d rot_y(double a) {
            return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
        }
        Eigen::Matrix3d rot_z(double a) {
            return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }

        constexpr double GEOMETRY_TOLERANCE = 1e-9;

    }  // namespace

    LegIk::LegIk(const RobotModel& model, std::string_view sole, std::string_view torso) : lm_(model, sole, torso) {
        const auto& chain      = lm_.q_indices();
        const std::string what = model.source() + ": leg '" + std::string(torso) + "' -> '" + std::string(sole) + "': ";
        if (chain.size() != 6) {
            throw ModelError(what + "expected 6 joints, found " + std::to_string(chain.size()));
        }
        // geometry at the zero configuration, in the torso frame
        KinematicsData data(model);
        forward_kinematics(model, data, model.neutral_configuration());
        const int t               = model.link_index(torso);
        const Eigen::Matrix3d Rtb = data.Rbl[static_cast<std::size_t>(t)].transpose();
        const auto in_torso_point = [&](int link) {
            return Eigen::Vector3d(
                Rtb * (data.rLBb[static_cast<std::size_t>(link)] - data.rLBb[static_cast<std::size_t>(t)]));
        };
        std::array<int, 6> joint_link{};
        std::array<Eigen::Vector3d, 6> point;
        const std::array<int, 6> expected_axis = {2, 0, 1, 1, 1, 0};  // z x y y y x
        const Eigen::VectorXd lo               = model.lower_limits();
        const Eigen::VectorXd hi               = model.upper_limits();
        for (int k = 0; k < 6; ++k) {
            q_index_[static_cast<std::size_t>(k)] = chain[static_cast<std::size_t>(k)];
            int link                              = -1;
            for (int i = 0; i < model.n_links(); ++i) {
                if (model.link(i).q_index == chain[static_cast<std::size_t>(k)]) {
                    link = i;
                }
            }
            const Link& l = model.link(link);
            if (l.joint_type == JointType::PRISMATIC) {
                throw ModelError(what + "joint '" + l.joint_name + "' is prismatic");
            }
            joint_link[static_cast<std::size_t>(k)] = link;
            point[static_cast<std::size_t>(k)]      = in_torso_point(link);
            const Eigen::Vector3d axis              = Rtb * data.Rbl[static_cast<std::size_t>(link)] * l.axis;
            const Eigen::Vector3d unit              = Eigen::Vector3d::Unit(expected_axis[static_cast<std::size_t>(k)]);
            if ((axis - unit).norm() < GEOMETRY_TOLERANCE) {
                sign_[static_cast<std::size_t>(k)] = 1.0;
            } else if ((axis + unit).norm() < GEOMETRY_TOLERANCE) {
                sign_[static_cast<std::size_t>(k)] = -1.0;
            } else {
                throw ModelError(what + "joint '" + l.joint_name + "' axis at zero configuration must be along torso " +
                                 "xyz"[expected_axis[static_cast<std::size_t>(k)]]);
            }
            lower_[static_cast<std::size_t>(k)] = lo[chain[static_cast<std::size_t>(k)]];
            upper_[static_cast<std::size_t>(k)] = hi[chain[static_cast<std::size_t>(k)]];
        }
        if ((point[1] - point[2]).norm() > GEOMETRY_TOLERANCE || (point[4] - point[5]).norm() > GEOMETRY_TOLERANCE) {
            throw ModelError(what + "hip roll/pitch and ankle pitch/roll axes must intersect");
        }
        const int s = lm_.target();
        rYTt_       = point[0];
        rHYt_       = point[1] - point[0];
        t0_         = point[3] - point[1];
        s0_         = point[4] - point[3];
        f0_         = in_torso_point(s) - point[4];
        Rs0_        = Rtb * data.Rbl[static_cast<std::size_t>(s)];
        if (std::abs(t0_.y()) > GEOMETRY_TOLERANCE || std::abs(s0_.y()) > GEOMETRY_TOLERANCE) {
            throw ModelError(what + "thigh and shin must lie in the sagittal plane at zero configuration");
        }
        L1_    = t0_.norm();
        L2_    = s0_.norm();
        kappa_ = wrap(pitch_angle(t0_) - pitch_angle(s0_));
    }

    LegIkClosedForm LegIk::solve_closed_form(const Eigen::Isometry3d& Hts, Eigen::Ref<Eigen::VectorXd> q) const {
        LegIkClosedForm out;
        if (!Hts.matrix().allFinite()) {
            return out;
        }
        out.reachable = true;
        // chain rotation without the sole's zero-pose rotation: rot_z(yaw) rot_x(roll) rot_y(pitch sum) rot_x(ankle
        // roll)
        const Eigen::Matrix3d R = Hts.linear() * Rs0_.transpose();
        const Eigen::Vector3d A = Hts.translation() - R * f0_;

        // hip yaw moves the hip point, which changes the ankle roll: iterate to the fixed point
        double psi = std::atan2(R(1, 0), R(0, 0));
        double phi = 0.0, beta = 0.0, gamma = 0.0;
        Eigen::Vector3d H = rYTt_ + rot_z(psi) * rHYt_;
        for (int it = 0; it < 50; ++it) {
            H                        = rYTt_ + rot_z(psi) * rHYt_;
            const Eigen::Vector3d r  = R.transpose() * (H - A);
            gamma                    = std::atan2(r.y(), r.z());
            const Eigen::Matrix3d Mz = R * rot_x(-gamma);
            const double psi_next    = std::atan2(-Mz(0, 1), Mz(1, 1));
            phi                      = std::asin(std::clamp(Mz(2, 1), -1.0, 1.0));
            beta                     = std::atan2(-Mz(2, 0), Mz(2, 2));
            out.yaw_iterations       = it + 1;
            const bool done          = std::abs(wrap(psi_next - psi)) < 1e-15;
            psi                      = psi_next;
            if (done) {
                break;
            }
        }
        H = rYTt_ + rot_z(psi) * rHYt_;

        // knee from the hip-ankle distance (law of cosines on the kinked thigh)
        const double D = (H - A).norm();
        double c       = (D * D - L1_ * L1_ - L2_ * L2_) / (2.0 * L1_ * L2_);
        if (c > 1.0 || c < -1.0) {
            out.reachable = false;
            c             = std::clamp(c, -1.0, 1.0);
        }
        const double knee = kappa_ + std::acos(c);

        // hip pitch: turn the hip-ankle vector of the bent leg onto the target's, in the hip-roll frame
        const Eigen::Vector3d v = t0_ + rot_y(knee) * s0_;
        const Eigen::Vector3d e = rot_x(-phi) * (rot_z(-psi) * (A - H));
        const double hip_pitch  = pitch_angle(e) - pitch_angle(v);
        const double ankle      = beta - hip_pitch - knee;

        // URDF signs and limits
        const std::array<double, 6> angles = {psi, phi, hip_pitch, knee, ankle, gamma};
        for (std::size_t k = 0; k < 6; ++k) {
            double value = wrap(sign_[k] * angles[k]);
            if (!std::isfinite(value)) {
                value         = 0.0;
                out.reachable = false;
            }
            if (value < lower_[k] || value > upper_[k]) {
                out.reachable = false;
                value         = std::clamp(value, lower_[k], upper_[k]);
            }
            q[q_index_[k]] = value;
        }
        return out;
    }

    IkResult LegIk::solve(const Eigen::Isometry3d& Hts, Eigen::Ref<Eigen::VectorXd> q, const IkOptions& options) {
        if (!Hts.matrix().allFinite()) {
            IkResult r;
            r.status = IkResult::Status::INVALID_TARGET;
            return r;
        }
        solve_closed_form(Hts, q);
        return lm_.solve(Hts, q, options);
    }

    IkResult LegIk::solve_warm(const Eigen::Isometry3d& Hts, Eigen::Ref<Eigen::VectorXd> q, const IkOptions& options) {
        return lm_.solve(Hts, q, options);
    }

}  // namespace kestrel::kinematics
