// SPDX-License-Identifier: MIT
#include "kestrel/math/Trajectory.hpp"

#include <stdexcept>
#include <string>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::math {

    Trajectory::Trajectory(std::span<const PoseWaypoint> waypoints) {
        set(waypoints);
    }

    void Trajectory::set(std::span<const PoseWaypoint> waypoints) {
        if (waypoints.size() < 2 || waypoints.size() > MAX_WAYPOINTS) {
            throw std::invalid_argument("Trajectory: needs 2.." + std::to_string(MAX_WAYPOINTS) + " waypoints, got " +
                                        std::to_string(waypoints.size()));
        }
        // split the pose waypoints into one knot list per axis (stack storage: no allocation)
        std::array<Knot, MAX_WAYPOINTS> knots{};
        const std::span<const Knot> used(knots.data(), waypoints.size());
        for (std::size_t axis = 0; axis < 6; ++axis) {
            const bool linear = axis < 3;
            const auto k      = static_cast<Eigen::Index>(axis % 3);
            for (std::size_t i = 0; i < waypoints.size(); ++i) {
                const PoseWaypoint& w = waypoints[i];
                knots[i]              = linear ? Knot{w.time, w.position[k], w.velocity[k], w.acceleration[k]}
                                               : Knot{w.time, w.rpy[k], w.rpy_velocity[k], w.rpy_acceleration[k]};
            }
            axes_[axis].set(used);
        }
    }

    Eigen::Vector3d Trajectory::position(double t) const {
        return {axes_[0].position(t), axes_[1].position(t), axes_[2].position(t)};
    }

    Eigen::Vector3d Trajectory::rpy(double t) const {
        return {axes_[3].position(t), axes_[4].position(t), axes_[5].position(t)};
    }

    Eigen::Vector3d Trajectory::velocity(double t) const {
        return {axes_[0].velocity(t), axes_[1].velocity(t), axes_[2].velocity(t)};
    }

    Eigen::Vector3d Trajectory::rpy_velocity(double t) const {
        return {axes_[3].velocity(t), axes_[4].velocity(t), axes_[5].velocity(t)};
    }

    Eigen::Vector3d Trajectory::acceleration(double t) const {
        return {axes_[0].acceleration(t), axes_[1].acceleration(t), axes_[2].acceleration(t)};
    }

    Eigen::Isometry3d Trajectory::pose(double t) const {
        return pose_from_rpy(position(t), rpy(t));
    }

}  // namespace kestrel::math
