// SPDX-License-Identifier: MIT
#include "kestrel/walk/LegSolver.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "kestrel/kinematics/LegIk.hpp"
#include "kestrel/kinematics/ServoMap.hpp"

namespace kestrel::walk {

    struct LegSolver::Impl {
        Impl(const kinematics::RobotModel& model,
             std::span<const std::string_view> servo_joints,
             std::string_view left_sole,
             std::string_view right_sole,
             std::string_view torso)
            : left(model, left_sole, torso),
              right(model, right_sole, torso),
              map(model, servo_joints),
              q(model.neutral_configuration()) {
            // which servo entries the two legs own, by their q indices
            for (kinematics::LegIk* leg : {&left, &right}) {
                for (int qi : leg->q_indices()) {
                    const int s = map.servo_index(qi);
                    if (s >= 0) {
                        leg_servos.push_back({s, qi});
                    }
                }
            }
        }
        kinematics::LegIk left;
        kinematics::LegIk right;
        kinematics::ServoMap map;
        Eigen::VectorXd q;
        std::vector<std::array<int, 2>> leg_servos;  ///< (servo index, q index) of every leg joint
        bool warm = false;
    };

    LegSolver::LegSolver(const kinematics::RobotModel& model,
                         std::span<const std::string_view> servo_joints,
                         std::string_view left_sole,
                         std::string_view right_sole,
                         std::string_view torso)
        : impl_(std::make_unique<Impl>(model, servo_joints, left_sole, right_sole, torso)) {}

    LegSolver::~LegSolver()                               = default;
    LegSolver::LegSolver(LegSolver&&) noexcept            = default;
    LegSolver& LegSolver::operator=(LegSolver&&) noexcept = default;

    void LegSolver::reset() {
        impl_->warm = false;
    }

    LegSolution LegSolver::solve(const Eigen::Isometry3d& Htl,
                                 const Eigen::Isometry3d& Htr,
                                 std::span<double> servo_positions) {
        Impl& m = *impl_;
        // warm start from last tick's answer: a few LM steps; cold (or after a miss) from the closed form
        const kinematics::IkResult l = m.warm ? m.left.solve_warm(Htl, m.q) : m.left.solve(Htl, m.q);
        const kinematics::IkResult r = m.warm ? m.right.solve_warm(Htr, m.q) : m.right.solve(Htr, m.q);
        m.warm                       = l.converged() && r.converged();

        for (const auto& [servo, qi] : m.leg_servos) {
            if (static_cast<std::size_t>(servo) < servo_positions.size()) {
                servo_positions[static_cast<std::size_t>(servo)] = m.q[qi];
            }
        }
        return {
            l.converged() && r.converged(), l.iterations + r.iterations, std::max(l.position_error, r.position_error)};
    }

}  // namespace kestrel::walk
