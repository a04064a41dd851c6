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

    /// How a simulated robot differs from a perfect one: sensor noise and bias, encoder play, latency, and small
    /// per-robot differences of mass, friction and servo strength. The defaults are realistic for a NUgus (an
    /// MPU-6500 class MEMS IMU read at 100 Hz, Dynamixel MX/XH servos with 12-bit encoders on the output shaft, four
    /// load cells per foot, a few milliseconds of bus delay each way); perfect() turns every term off. Everything is
    /// drawn from the world's seed: the same seed gives the same robot and the same noise stream.
    struct NoiseDescription {
        // inertial sensors: white noise per reading, plus a constant bias per axis drawn once per robot
        double accelerometer      = 0.05;   ///< m/s^2, standard deviation per reading
        double accelerometer_bias = 0.05;   ///< m/s^2, standard deviation of each axis' bias
        double gyroscope          = 0.005;  ///< rad/s, standard deviation per reading
        double gyroscope_bias     = 0.005;  ///< rad/s, standard deviation of each axis' bias (0.3 deg/s)
        // encoders: play, then white noise, then quantisation to the encoder resolution
        double joint_position = 0.0005;  ///< rad, standard deviation before quantisation
        /// rad, width of the gear play: the reading follows the joint only once it has moved this far back (a
        /// backlash dead band), so a reversal lags by up to this much
        double joint_backlash = 0.002;
        double joint_velocity = 0.02;  ///< rad/s, standard deviation
        // foot load cells
        double foot_touch       = 0.5;   ///< N, standard deviation per zone (readings stay >= 0)
        double foot_touch_scale = 0.05;  ///< relative, standard deviation of each zone's gain error
        // commands
        double servo_target = 0.0;  ///< rad, standard deviation added to each new servo target
        // latency of the servo bus
        double sensor_latency  = 0.002;  ///< s, a reading describes the robot this long before it is read
        double control_latency = 0.004;  ///< s, a servo target acts this long after it is set
        // the robot itself: each factor is 1 + a uniform draw in +-variation, per robot and seed
        double mass_variation     = 0.05;  ///< relative, each link's mass and inertia
        double friction_variation = 0.1;   ///< relative, the sliding friction of the robot's geoms (feet included)
        double servo_variation    = 0.05;  ///< relative, each servo's gains and torque limit

        /// Every term zero: exact readings, no delay, the nominal robot (for tests of the world itself).
        static NoiseDescription perfect() {
            NoiseDescription n;
            n.accelerometer = n.accelerometer_bias = n.gyroscope = n.gyroscope_bias = 0.0;
            n.joint_position = n.joint_backlash = n.joint_velocity = 0.0;
            n.foot_touch = n.foot_touch_scale = n.servo_target = 0.0;
            n.sensor_latency = n.control_latency = 0.0;
            n.mass_variation = n.friction_variation = n.servo_variation = 0.0;
            return n;
        }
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
        std::uint64_t seed    = 0;      ///< seeds the robots' variations and all sensor and servo noise
        NoiseDescription noise{};       ///< realistic by default; NoiseDescription::perfect() for exact readings
        int overview_width  = 1280;     ///< px, the overview camera's picture
        int overview_height = 720;      ///< px
    };

}  // namespace kestrel::sim
