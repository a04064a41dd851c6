// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cmath>
#include <string_view>
#include <vector>

#include "kestrel/config/Config.hpp"
#include "kestrel/kinematics/RobotModel.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/nugus/SimRobot.hpp"
#include "kestrel/sim/World.hpp"
#include "kestrel/walk/LegSolver.hpp"
#include "kestrel/walk/VelocityLimiter.hpp"
#include "kestrel/walk/WalkConfig_config.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::walk::test {

    /// The URDF joint of every NUgus servo, in ServoID order (the NUgus' one list, nugus::SERVO_JOINTS).
    inline const std::array<std::string_view, nugus::SERVO_COUNT>& nugus_joints() {
        return nugus::SERVO_JOINTS;
    }

    /// The shipped Walk.yaml: the walk parameters and the arm pose.
    struct WalkFile {
        WalkConfig walk{};
        double shoulder_pitch = 1.7;   ///< rad
        double shoulder_roll  = 0.2;   ///< rad, outwards
        double elbow          = -0.7;  ///< rad
    };
    inline void read(config::Reader& r, WalkFile& f) {
        r.object("walk", f.walk).section("arms", [&](config::Reader& a) {
            a.field("shoulder_pitch", f.shoulder_pitch).field("shoulder_roll", f.shoulder_roll).field("elbow", f.elbow);
        });
    }
    inline WalkFile walk_file() {
        return config::read_file<WalkFile>(std::filesystem::path(KESTREL_SOURCE_DIR) /
                                           "module/skill/Walk/config/Walk.yaml");
    }

    /// Arms held beside the torso while walking (Walk.yaml arms), head straight.
    inline void walking_arms(std::vector<double>& q) {
        using nugus::ServoID;
        const WalkFile f                           = walk_file();
        q[nugus::index(ServoID::R_SHOULDER_PITCH)] = f.shoulder_pitch;
        q[nugus::index(ServoID::L_SHOULDER_PITCH)] = f.shoulder_pitch;
        q[nugus::index(ServoID::R_SHOULDER_ROLL)]  = -f.shoulder_roll;
        q[nugus::index(ServoID::L_SHOULDER_ROLL)]  = f.shoulder_roll;
        q[nugus::index(ServoID::R_ELBOW)]          = f.elbow;
        q[nugus::index(ServoID::L_ELBOW)]          = f.elbow;
        q[nugus::index(ServoID::HEAD_YAW)]         = 0.0;
        q[nugus::index(ServoID::HEAD_PITCH)]       = 0.0;
    }

    /// One simulated NUgus driven open loop by the walk engine and leg IK at 100 Hz, physics at 500 Hz.
    class SimWalker {
    public:
        static constexpr double CONTROL_DT = 0.01;  ///< s
        static constexpr int SUBSTEPS      = 5;     ///< physics steps per control tick

        /// The robot with the shipped Walk.yaml parameters.
        explicit SimWalker(std::uint64_t seed = 0, sim::NoiseDescription noise = {})
            : SimWalker(walk_file().walk, seed, noise) {}
        explicit SimWalker(const WalkConfig& config, std::uint64_t seed = 0, sim::NoiseDescription noise = {})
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
            w.robot = nugus::sim_robot();
            // beside the field's long axis (y = -2.2 m): no goal in the way however far it walks either way
            w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-1.0, -2.2, 0.0), targets_});
            w.ball_position = Eigen::Vector3d(0.0, 2.5, w.ball.radius);  // out of the way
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

namespace kestrel::walk::test {

    /// What a walk of a number of steps achieved, measured on the simulator's ground truth.
    struct WalkOutcome {
        bool fell             = false;
        double seconds        = 0.0;                      ///< s of walking (command on)
        Eigen::Vector2d moved = Eigen::Vector2d::Zero();  ///< m, torso displacement in the start heading's frame
        double turned         = 0.0;                      ///< rad, accumulated torso yaw change
    };

    /// Stands for a second, walks `steps` steps with `command`, then stops and settles for two seconds.
    inline WalkOutcome walk_steps(SimWalker& robot, const Eigen::Vector3d& command, int steps) {
        WalkOutcome out;
        if (!robot.run(1.0, Eigen::Vector3d::Zero())) {
            out.fell = true;
            return out;
        }
        const Eigen::Isometry3d start = robot.world().Hft(0);
        const std::uint64_t first     = robot.walk().step_count();
        double yaw                    = std::atan2(start.linear()(1, 0), start.linear()(0, 0));
        const double start_yaw        = yaw;
        double unwrapped              = yaw;
        auto follow_yaw               = [&]() {
            const Eigen::Matrix3d R = robot.world().Hft(0).linear();
            const double now        = std::atan2(R(1, 0), R(0, 0));
            double d                = now - yaw;
            d                       = std::atan2(std::sin(d), std::cos(d));
            unwrapped += d;
            yaw = now;
        };
        while (robot.walk().step_count() < first + static_cast<std::uint64_t>(steps)) {
            robot.tick(command);
            out.seconds += SimWalker::CONTROL_DT;
            follow_yaw();
            if (robot.fallen() || out.seconds > 3.0 * steps) {
                out.fell = robot.fallen();
                break;
            }
        }
        for (int i = 0; i < 200 && !out.fell; ++i) {
            robot.tick(Eigen::Vector3d::Zero());
            follow_yaw();
            out.fell = robot.fallen();
        }
        const Eigen::Vector3d d =
            start.linear().transpose() * (robot.world().Hft(0).translation() - start.translation());
        out.moved  = d.head<2>();
        out.turned = unwrapped - start_yaw;
        return out;
    }

}  // namespace kestrel::walk::test
