// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/HeadIk.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"

namespace kestrel::kinematics {

    HeadIk::HeadIk(const RobotModel& model, std::string_view camera, std::string_view base)
        : chain_(model, camera, base), work_(model.neutral_configuration()) {
        const auto& chain = chain_.q_indices();
        if (chain.size() != 2) {
            throw ModelError(model.source() + ": head '" + std::string(base) + "' -> '" + std::string(camera) +
                             "': expected 2 joints (yaw, pitch), found " + std::to_string(chain.size()));
        }
        yaw_q_                   = chain[0];
        pitch_q_                 = chain[1];
        const Eigen::VectorXd lo = model.lower_limits();
        const Eigen::VectorXd hi = model.upper_limits();
        yaw_lower_               = lo[yaw_q_];
        yaw_upper_               = hi[yaw_q_];
        pitch_lower_             = lo[pitch_q_];
        pitch_upper_             = hi[pitch_q_];
        // the yaw axis point seeds the analytic first guess
        KinematicsData data(model);
        forward_kinematics(model, data, model.neutral_configuration());
        const int b = model.link_index(base);
        for (int i = 0; i < model.n_links(); ++i) {
            if (model.link(i).q_index == yaw_q_) {
                rNBb_ = data.Rbl[static_cast<std::size_t>(b)].transpose() *
                        (data.rLBb[static_cast<std::size_t>(i)] - data.rLBb[static_cast<std::size_t>(b)]);
            }
        }
    }

    Eigen::Vector3d HeadIk::pointing_error(const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Vector3d& target,
                                           bool at_infinity) {
        const Eigen::Isometry3d Hbc = chain_.chain_pose(q);
        Eigen::Vector3d u           = at_infinity ? target : Eigen::Vector3d(target - Hbc.translation());
        const double n              = u.norm();
        u                           = n > 0.0 ? Eigen::Vector3d(u / n) : Hbc.linear().col(0);
        // difference of unit vectors: zero only when aligned (a cross product would also vanish looking away)
        return Hbc.linear().col(0) - u;
    }

    HeadIkResult HeadIk::solve(const Eigen::Vector3d& target, bool at_infinity, Eigen::Ref<Eigen::VectorXd> q) {
        HeadIkResult result;
        if (!target.allFinite() || (at_infinity && !(target.norm() > 0.0))) {
            return result;
        }
        // analytic guess for a camera on the joint axes
        const Eigen::Vector3d d = at_infinity ? target : Eigen::Vector3d(target - rNBb_);
        work_                   = q;
        work_[yaw_q_]           = std::atan2(d.y(), d.x());
        work_[pitch_q_]         = std::atan2(-d.z(), std::hypot(d.x(), d.y()));

        // Gauss-Newton on the 2-DOF pointing error with a forward-difference Jacobian (a 3-link chain: cheap)
        constexpr double H = 1e-7;
        Eigen::Vector3d e  = pointing_error(work_, target, at_infinity);
        for (int it = 0; it < 30 && e.norm() > 1e-12; ++it) {
            Eigen::Matrix<double, 3, 2> J;
            for (int k = 0; k < 2; ++k) {
                const int qi = k == 0 ? yaw_q_ : pitch_q_;
                work_[qi] += H;
                J.col(k) = (pointing_error(work_, target, at_infinity) - e) / H;
                work_[qi] -= H;
            }
            const Eigen::Matrix2d JtJ = J.transpose() * J + 1e-12 * Eigen::Matrix2d::Identity();
            const Eigen::Vector2d dq  = -JtJ.ldlt().solve(J.transpose() * e);
            if (!dq.allFinite()) {
                break;
            }
            work_[yaw_q_] += dq[0];
            work_[pitch_q_] += dq[1];
            e                 = pointing_error(work_, target, at_infinity);
            result.iterations = it + 1;
        }
        result.converged = e.norm() < 1e-9;

        // limits: clamp and report
        const double yaw     = std::remainder(work_[yaw_q_], 2.0 * std::numbers::pi);
        const double pitch   = std::remainder(work_[pitch_q_], 2.0 * std::numbers::pi);
        result.yaw           = std::clamp(yaw, yaw_lower_, yaw_upper_);
        result.pitch         = std::clamp(pitch, pitch_lower_, pitch_upper_);
        result.within_limits = result.yaw == yaw && result.pitch == pitch;
        q[yaw_q_]            = result.yaw;
        q[pitch_q_]          = result.pitch;
        // error as an angle at what was written (the clamped pose when outside the limits)
        work_[yaw_q_]               = result.yaw;
        work_[pitch_q_]             = result.pitch;
        const Eigen::Isometry3d Hbc = chain_.chain_pose(work_);
        Eigen::Vector3d u           = at_infinity ? target : Eigen::Vector3d(target - Hbc.translation());
        u.normalize();
        result.error = std::acos(std::clamp(Hbc.linear().col(0).dot(u), -1.0, 1.0));
        return result;
    }

    HeadIkResult HeadIk::look_at(const Eigen::Vector3d& rTBb, Eigen::Ref<Eigen::VectorXd> q) {
        return solve(rTBb, false, q);
    }

    HeadIkResult HeadIk::look_along(const Eigen::Vector3d& uTBb, Eigen::Ref<Eigen::VectorXd> q) {
        return solve(uTBb, true, q);
    }

}  // namespace kestrel::kinematics
