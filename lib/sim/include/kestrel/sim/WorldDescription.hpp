// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kestrel/field/FieldDescription.hpp"
#include "kestrel/sim/RobotSpec.hpp"

namespace kestrel::sim {

    /// The match ball: a FIFA size-1 ball. Size 1 has a 46-51 cm circumference (0.146-0.162 m diameter) and weighs
    /// about 200 g; 0.15 m and 0.2 kg sit in the middle of that. Vision and localisation must use the same radius.
    struct BallDescription {
        double radius           = 0.075;  ///< m
        double mass             = 0.2;    ///< kg, a thin shell: inertia 2/3 m r^2
        double sliding_friction = 0.8;    ///< against turf and robots
        /// m, rolling resistance arm: a free-rolling ball slows by about 3/5 g * this / radius (0.7 m/s^2 here)
        double rolling_friction  = 0.009;
        double spinning_friction = 0.005;  ///< m
    };

    /// Which side a robot plays for; sets the colour of its torso and head.
    enum class Team { RED, BLUE };

    /// One robot in the world. Robots share the world's RobotSpec; each gets a name prefix for its bodies,
    /// joints, actuators, sensors and camera.
    struct RobotPlacement {
        std::string prefix;  ///< e.g. "red1_"; must be unique and non-empty
        Team team            = Team::RED;
        Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< (m, m, rad) x, y and yaw of the torso in the field frame
        std::vector<double> joints;  ///< rad, servo order; empty gives the zero pose. Feet are set flat on the ground.
    };

    /// Gaussian noise (standard deviations) added to readings and commands; zero turns each off.
    struct NoiseDescription {
        double accelerometer  = 0.0;  ///< m/s^2
        double gyroscope      = 0.0;  ///< rad/s
        double joint_position = 0.0;  ///< rad, before quantisation to the encoder resolution
        double joint_velocity = 0.0;  ///< rad/s
        double servo_target   = 0.0;  ///< rad, added to each new servo target
    };

    /// A whole simulated world: the field, goals, ball and robots, and how it is stepped.
    struct WorldDescription {
        field::FieldDescription field{};
        BallDescription ball{};
        Eigen::Vector3d ball_position{0.0, 0.0, 0.075};  ///< (m) initial ball centre in the field frame
        RobotSpec robot{};                               ///< the robot type (when robots is not empty)
        std::vector<RobotPlacement> robots;
        double timestep       = 0.002;  ///< s, physics step
        int solver_iterations = 50;     ///< Newton solver iterations per step
        std::uint64_t seed    = 0;      ///< seeds all sensor and servo noise
        NoiseDescription noise{};
        int overview_width  = 1280;  ///< px, the overview camera's picture
        int overview_height = 720;   ///< px
    };

}  // namespace kestrel::sim
