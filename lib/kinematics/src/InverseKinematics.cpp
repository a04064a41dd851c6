// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/InverseKinematics.hpp"

#include <algorithm>
#include <cmath>

#include "JointMotion.hpp"

namespace kestrel::kinematics {

    namespace {
        bool all_finite(const Eigen::Isometry3d& H) {
            return H.matrix().allFinite();
        }
    }  // namespace

    Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& current, const Eigen::Isometry3d& desired) {
        Eigen::Matrix<double, 6, 1> e;
        e.head<3>() = desired.translation() - current.translation();
        // rotation vector of the residual rotation; AngleAxis handles the near-zero and near-pi cases
        const Eigen::AngleAxisd residual(Eigen::Matrix3d(desired.linear() * current.linear().transpose()));
        e.tail<3>() = residual.axis() * residual.angle();
        return e;
    }

    IkSolver::IkSolver(const RobotModel& model, std::string_view target, std::string_view source)
        : model_(&model), target_(model.link_index(target)), source_(model.link_index(source)) {
        if (target_ == source_ || !model.is_ancestor(source_, target_)) {
            throw ModelError(model.source() + ": IK chain: link '" + std::string(source) + "' is not an ancestor of '" +
                             std::string(target) + "'");
        }
        // the chain, collected tip to root, then reversed
        for (int i = target_; i != source_; i = model.link(i).parent) {
            chain_links_.push_back(i);
        }
        std::reverse(chain_links_.begin(), chain_links_.end());
        for (int i : chain_links_) {
            const Link& l = model.link(i);
            if (l.joint_type == JointType::FLOATING) {
                throw ModelError(model.source() + ": IK chain '" + std::string(source) + "' -> '" +
                                 std::string(target) + "': floating joint '" + l.joint_name + "' is not supported");
            }
            dof_slot_.push_back(l.nq == 1 ? static_cast<int>(chain_q_.size()) : -1);
            if (l.nq == 1) {
                chain_q_.push_back(l.q_index);
            }
        }
        const auto n = static_cast<Eigen::Index>(chain_q_.size());
        R_.assign(chain_links_.size(), Eigen::Matrix3d::Identity());
        r_.assign(chain_links_.size(), Eigen::Vector3d::Zero());
        J_                       = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n);
        H_                       = Eigen::MatrixXd::Zero(n, n);
        g_                       = Eigen::VectorXd::Zero(n);
        step_                    = Eigen::VectorXd::Zero(n);
        q_trial_                 = Eigen::VectorXd::Zero(model.n_q());
        lower_                   = Eigen::VectorXd::Zero(n);
        upper_                   = Eigen::VectorXd::Zero(n);
        const Eigen::VectorXd lo = model.lower_limits();
        const Eigen::VectorXd hi = model.upper_limits();
        for (Eigen::Index k = 0; k < n; ++k) {
            lower_[k] = lo[chain_q_[static_cast<std::size_t>(k)]];
            upper_[k] = hi[chain_q_[static_cast<std::size_t>(k)]];
        }
        // factorise once here: sizes the workspace and sets its status (Eigen leaves it unset until compute)
        H_.setIdentity();
        ldlt_.compute(H_);
        H_.setZero();
    }

    void IkSolver::chain_fk(const Eigen::Ref<const Eigen::VectorXd>& q, bool with_jacobian) {
        // poses of the chain links in the source frame
        Eigen::Matrix3d Rprev = Eigen::Matrix3d::Identity();
        Eigen::Vector3d rprev = Eigen::Vector3d::Zero();
        for (std::size_t c = 0; c < chain_links_.size(); ++c) {
            const Link& l = model_->link(chain_links_[c]);
            Eigen::Vector3d rLPp;
            Eigen::Matrix3d Rpl;
            detail::joint_transform(l, l.nq == 1 ? q[l.q_index] : 0.0, Rpl, rLPp);
            r_[c].noalias() = rprev + Rprev * rLPp;
            R_[c].noalias() = Rprev * Rpl;
            Rprev           = R_[c];
            rprev           = r_[c];
        }
        if (!with_jacobian) {
            return;
        }
        // geometric Jacobian of the target origin in the source frame
        const Eigen::Vector3d& tip = r_.back();
        for (std::size_t c = 0; c < chain_links_.size(); ++c) {
            const int slot = dof_slot_[c];
            if (slot < 0) {
                continue;
            }
            const Link& l              = model_->link(chain_links_[c]);
            const Eigen::Vector3d axis = R_[c] * l.axis;
            if (l.joint_type == JointType::PRISMATIC) {
                J_.block<3, 1>(0, slot) = axis;
                J_.block<3, 1>(3, slot).setZero();
            } else {
                J_.block<3, 1>(0, slot) = axis.cross(tip - r_[c]);
                J_.block<3, 1>(3, slot) = axis;
            }
        }
    }

    Eigen::Isometry3d IkSolver::chain_pose(const Eigen::Ref<const Eigen::VectorXd>& q) {
        chain_fk(q, false);
        Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
        H.linear()          = R_.back();
        H.translation()     = r_.back();
        return H;
    }

    IkResult IkSolver::solve(const Eigen::Isometry3d& Hst, Eigen::Ref<Eigen::VectorXd> q, const IkOptions& options) {
        IkResult result;
        if (!all_finite(Hst)) {
            result.status = IkResult::Status::INVALID_TARGET;
            return result;
        }
        const auto n = static_cast<Eigen::Index>(chain_q_.size());
        // a non-finite or out-of-range warm start is replaced by the nearest valid configuration
        for (Eigen::Index k = 0; k < n; ++k) {
            double& qk = q[chain_q_[static_cast<std::size_t>(k)]];
            if (!std::isfinite(qk)) {
                // the middle of the range is a safer start than a limit (e.g. a bent rather than locked knee)
                const bool bounded = std::isfinite(lower_[k]) && std::isfinite(upper_[k]);
                qk                 = bounded ? 0.5 * (lower_[k] + upper_[k]) : std::clamp(0.0, lower_[k], upper_[k]);
            }
            if (options.respect_limits) {
                qk = std::clamp(qk, lower_[k], upper_[k]);
            }
        }

        const auto error_of = [&](const Eigen::Ref<const Eigen::VectorXd>& qq, bool jac) {
            chain_fk(qq, jac);
            Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
            H.linear()          = R_.back();
            H.translation()     = r_.back();
            return pose_error(H, Hst);
        };

        Eigen::Matrix<double, 6, 1> e = error_of(q, true);
        double cost                   = e.squaredNorm();
        double lambda                 = options.initial_damping;
        q_trial_                      = q;
        bool need_jacobian            = false;
        while (true) {
            if (e.head<3>().norm() < options.tolerance && e.tail<3>().norm() < options.tolerance) {
                result.status = IkResult::Status::CONVERGED;
                break;
            }
            if (result.iterations >= options.max_iterations || lambda > 1e12) {
                break;
            }
            if (need_jacobian) {
                error_of(q, true);
                need_jacobian = false;
            }
            // damped normal equations with Marquardt scaling (floored so joints that barely move stay damped)
            H_.noalias() = J_.transpose() * J_;
            g_.noalias() = J_.transpose() * e;
            for (Eigen::Index k = 0; k < n; ++k) {
                H_(k, k) += lambda * std::max(H_(k, k), 1e-9);
            }
            ldlt_.compute(H_);
            step_ = g_;
            ldlt_.solveInPlace(step_);
            if (options.respect_limits) {
                // joints resting on a limit that the step pushes further out are held, and the rest re-solved,
                // so the free joints do not follow a step planned for a joint that cannot move
                bool blocked = false;
                for (Eigen::Index k = 0; k < n; ++k) {
                    const double qk = q[chain_q_[static_cast<std::size_t>(k)]];
                    if ((qk <= lower_[k] && step_[k] < 0.0) || (qk >= upper_[k] && step_[k] > 0.0)) {
                        H_.row(k).setZero();
                        H_.col(k).setZero();
                        H_(k, k) = 1.0;
                        g_[k]    = 0.0;
                        blocked  = true;
                    }
                }
                if (blocked) {
                    ldlt_.compute(H_);
                    step_ = g_;
                    ldlt_.solveInPlace(step_);
                }
            }
            ++result.iterations;
            for (Eigen::Index k = 0; k < n; ++k) {
                const auto qi = chain_q_[static_cast<std::size_t>(k)];
                double value  = q[qi] + step_[k];
                if (options.respect_limits) {
                    value = std::clamp(value, lower_[k], upper_[k]);
                }
                q_trial_[qi] = value;
            }
            const Eigen::Matrix<double, 6, 1> e_trial = error_of(q_trial_, true);
            const double trial_cost                   = e_trial.squaredNorm();
            if (std::isfinite(trial_cost) && trial_cost < cost) {
                // accept: the Jacobian computed with the trial is the one at the new point
                for (int qi : chain_q_) {
                    q[qi] = q_trial_[qi];
                }
                e      = e_trial;
                cost   = trial_cost;
                lambda = std::max(lambda * 0.1, 1e-12);
            } else {
                // reject: restore the Jacobian at the current point before the next try
                lambda *= 10.0;
                need_jacobian = true;
            }
        }
        result.position_error    = e.head<3>().norm();
        result.orientation_error = e.tail<3>().norm();
        return result;
    }

}  // namespace kestrel::kinematics
