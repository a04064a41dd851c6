// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <filesystem>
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

    /// Everything the world builder needs to know about one kind of robot.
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

    /// The NUgus of robot/nugus: its URDF, its 20 servos in ServoID order (kestrel::nugus::SERVO_TABLE: joints and
    /// ranges) with the simulated servo parameters of motion.md §1.7 (mjlab PD gains, effort limits and armature
    /// per servo model), the encoder resolution, the `imu` frame and the head camera `left_camera` with its
    /// default lens (640 x 480, 90 degree rectilinear, robot/nugus/camera.yaml).
    RobotSpec nugus_robot();
    /// The same with another URDF file (a variant of the NUgus); sim::Error naming the file if it cannot be read,
    /// is not a valid URDF (kinematics::parse_urdf_file's message) or lacks a NUgus joint.
    RobotSpec nugus_robot(const std::filesystem::path& urdf);

    /// The standing pose of the NUgus in ServoID order (rad): the mjlab stand keyframe with symmetric legs
    /// (hip roll +-0.163, hip pitch -0.904, knee 1.20, ankle pitch -0.51, ankle roll -+0.166, arms down).
    std::vector<double> nugus_stand_pose();

}  // namespace kestrel::sim
