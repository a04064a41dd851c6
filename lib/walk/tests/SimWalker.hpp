// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "kestrel/kinematics/RobotModel.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/sim/World.hpp"
#include "kestrel/walk/LegSolver.hpp"
#include "kestrel/walk/VelocityLimiter.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::walk::test {

    /// The URDF joint of every NUgus servo, in ServoID order.
    inline std::array<std::string_view, nugus::SERVO_COUNT> nugus_joints() {
        std::array<std::string_view, nugus::SERVO_COUNT> joints{};
        for (std::size_t i = 0; i < nugus::SERVO_COUNT; ++i) {
            joints[i] = nugus::SERVO_TABLE[i].joint;
        }
        return joints;
    }

    /// Arms held beside the torso while walking (motion.md 2.2), head straight.
    inline void walking_arms(std::vector<double>& q) {
        using nugus::ServoID;
        q[nugus::index(ServoID::R_SHOULDER_PITCH)] = 1.7;
        q[nugus::index(ServoID::L_SHOULDER_PITCH)] = 1.7;
        q[nugus::index(ServoID::R_SHOULDER_ROLL)]  = -0.2;
        q[nugus::index(ServoID::L_SHOULDER_ROLL)]  = 0.2;
        q[nugus::index(ServoID::R_ELBOW)]          = -0.7;
        q[nugus::index(ServoID::L_ELBOW)]          = -0.7;
        q[nugus::index(ServoID::HEAD_YAW)]         = 0.0;
        q[nugus::index(ServoID::HEAD_PITCH)]       = 0.0;
    }

    /// One simulated NUgus driven open loop by the walk engine and leg IK at 100 Hz, physics at 500 Hz.
    class SimWalker {
    public:
        static constexpr double CONTROL_DT = 0.01;  ///< s
        static constexpr int SUBSTEPS      = 5;     ///< physics steps per control tick

        explicit SimWalker(const WalkConfig& config = {}, std::uint64_t seed = 0, sim::NoiseDescription noise = {})
            : model_(kinematics::parse_urdf_file(nugus::robot_files().urdf)),
              walk_(config),
              limiter_(config.acceleration),
              legs_(model_, nugus_joints()),
              targets_(nugus::SERVO_COUNT, 0.0),
              world_(describe(seed, noise)) {}

        /// One control tick with the walk command (m/s, m/s, rad/s) in the torso frame.
        void tick(const Eigen::Vector3d& command) {
            walk_.update(CONTROL_DT, limiter_.update(CONTROL_DT, command));
            legs_.solve(walk_.foot_pose(Side::LEFT), walk_.foot_pose(Side::RIGHT), targets_);
            for (int s = 0; s < static_cast<int>(targets_.size()); ++s) {
                world_.set_servo(0, s, sim::ServoTarget{targets_[static_cast<std::size_t>(s)], 1.0, true});
            }
            world_.step(SUBSTEPS);
        }
        /// Runs `seconds` of ticks with a constant command; returns false as soon as the robot falls.
        bool run(double seconds, const Eigen::Vector3d& command) {
            const int n = static_cast<int>(seconds / CONTROL_DT + 0.5);
            for (int i = 0; i < n; ++i) {
                tick(command);
                if (fallen()) {
                    return false;
                }
            }
            return true;
        }
        /// Torso z axis tipped past ~45 degrees or torso below 0.3 m (motion.md 9.12).
        [[nodiscard]] bool fallen() const {
            const Eigen::Isometry3d H = world_.Hft(0);
            return H.linear()(2, 2) < 0.7 || H.translation().z() < 0.3;
        }

        sim::World& world() { return world_; }
        WalkGenerator& walk() { return walk_; }
        const std::vector<double>& targets() const { return targets_; }

    private:
        sim::WorldDescription describe(std::uint64_t seed, const sim::NoiseDescription& noise) {
            // start in the engine's parked pose, solved by the same IK that drives the walk
            walking_arms(targets_);
            legs_.solve(walk_.foot_pose(Side::LEFT), walk_.foot_pose(Side::RIGHT), targets_);
            sim::WorldDescription w;
            w.robot = sim::nugus_robot(nugus::robot_files().urdf);
            w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-3.0, 0.0, 0.0), targets_});
            w.ball_position = Eigen::Vector3d(4.0, 2.5, w.ball.radius);  // out of the way
            w.seed          = seed;
            w.noise         = noise;
            return w;
        }

        kinematics::RobotModel model_;
        WalkGenerator walk_;
        VelocityLimiter limiter_;
        LegSolver legs_;
        std::vector<double> targets_;
        sim::World world_;
    };

}  // namespace kestrel::walk::test
