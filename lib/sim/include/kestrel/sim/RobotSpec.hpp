// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/kinematics/RobotModel.hpp"
#include "kestrel/visualmesh/Lens.hpp"

namespace kestrel::sim {

    /// The simulated servo: a PD actuator whose whole output is clamped, plus the joint's passive dynamics.
    /// tau = clamp(gain * kp (q* - q) - gain * kd qdot, +-force_limit), gain in [0, 1]; torque off gives tau = 0.
    struct ServoParameters {
        double kp           = 0.0;  ///< N m / rad
        double kd           = 0.0;  ///< N m s / rad
        double force_limit  = 0.0;  ///< N m
        double armature     = 0.0;  ///< kg m^2, reflected rotor inertia
        double damping      = 0.0;  ///< N m s / rad, passive joint damping (acts when limp too)
        double frictionloss = 0.0;  ///< N m, dry friction of the gearbox
    };

    /// One servo of the robot, in the robot's servo order (ServoID order for the NUgus).
    struct ServoSpec {
        std::string name;   ///< e.g. "R_HIP_PITCH"
        std::string joint;  ///< URDF joint it drives, e.g. "right_hip_pitch"
        ServoParameters parameters;
        double lower = 0.0;  ///< rad, joint range enforced by the simulator
        double upper = 0.0;  ///< rad
    };

    /// Everything the world builder needs to know about one kind of robot. The simulator knows no particular robot:
    /// robot/common's kestrel::robot::load_robot reads one from a robot folder (kestrel::nugus::sim_robot() for
    /// robot/nugus), and tests may build one by hand.
    struct RobotSpec {
        /// kinematic tree, masses, joint limits and collision boxes (lib/kinematics' URDF model); shared because it
        /// is immutable and every copy of a world description (World, Simulator, match runner) reads the same one
        std::shared_ptr<const kinematics::RobotModel> model;
        std::vector<ServoSpec> servos;   ///< servo order = index in servo targets and sensor readings
        std::string imu_link = "torso";  ///< accelerometer and gyro sit at this link's origin, in its axes
        /// links holding the foot collision boxes (left, right); friction and the touch sensors go on them
        std::array<std::string, 2> foot_links{"left_foot", "right_foot"};
        /// sole frames (left, right): x forward, z up; the touch sensors' corners are named in this frame
        std::array<std::string, 2> sole_links{"left_foot_base", "right_foot_base"};
        std::string camera_link = "left_camera";  ///< head camera frame {c}: x optical axis, y left, z up
        /// the head camera's lens; MuJoCo 2.2.2 renders rectilinear lenses without distortion or centre offset
        visualmesh::Lens lens     = visualmesh::rectilinear_lens(640, 480, 1.5707963267948966);
        double encoder_resolution = 0.0015339807878856412;  ///< rad per count (2 pi / 4096)
        double foot_friction      = 1.0;                    ///< sliding friction coefficient of the soles on turf
    };

}  // namespace kestrel::sim
