// SPDX-License-Identifier: MIT
// The robot demo: one NUgus in the simulated field stands, walks to a ball 3 m away, turns to face the opponent
// goal, kicks, and prints what happened. The ball's and its own position come from the simulator's ground truth
// through GroundTruthStandIn (until vision and localisation exist). The walk, leg IK, scripts and sensor filter
// are the project's libraries and modules; the play itself (DemoPlay) is a plain reactor, standing in for the
// Director-based skills. `--video out.mp4` records the overview camera through ffmpeg.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include "GroundTruthStandIn.hpp"
#include "Lockstep.hpp"
#include "SensorFilter.hpp"
#include "Simulator.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/framework/ConsoleLogHandler.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/math/Rotation.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/script/Script_config.hpp"
#include "kestrel/sim/Renderer.hpp"
#include "kestrel/walk/LegSolver.hpp"
#include "kestrel/walk/VelocityLimiter.hpp"
#include "kestrel/walk/WalkConfig_config.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::demo {

    const std::filesystem::path SOURCE = KESTREL_SOURCE_DIR;

    /// Walk.yaml: the walk parameters and the arm pose held while walking.
    struct WalkFile {
        walk::WalkConfig walk{};
        double shoulder_pitch = 1.7;
        double shoulder_roll  = 0.2;
        double elbow          = -0.7;
    };
    void read(config::Reader& r, WalkFile& f) {
        r.object("walk", f.walk).section("arms", [&](config::Reader& a) {
            a.field("shoulder_pitch", f.shoulder_pitch).field("shoulder_roll", f.shoulder_roll).field("elbow", f.elbow);
        });
    }

    /// What the demo measured.
    struct Outcome {
        bool kicked                 = false;
        int falls                   = 0;
        double walked               = 0.0;  ///< m, torso path length on the ground
        double ball_travel          = 0.0;  ///< m
        double kick_time            = 0.0;  ///< s from start to the kick
        double ball_aim_error       = 0.0;  ///< rad between the ball travel and the direction to the goal centre
        Eigen::Vector3d ball_before = Eigen::Vector3d::Zero();
    };

    /// The play: stand, walk to the kicking spot behind the ball facing the goal, stop, kick with the foot on the
    /// ball's side, watch. Consumes Sensors (100 Hz), StandInBall, StandInSelf; emits ServoTargets.
    class DemoPlay : public Reactor {
    public:
        enum class Phase { STAND, APPROACH, SETTLE, KICK, WATCH, DONE };

        DemoPlay(Environment env, const Eigen::Vector2d& goal, Outcome& outcome)
            : Reactor(std::move(env)),
              file_(config::read_file<WalkFile>(SOURCE / "module/skill/Walk/config/Walk.yaml")),
              model_(kinematics::parse_urdf_file(nugus::robot_files().urdf)),
              walk_(file_.walk),
              limiter_(file_.walk.acceleration),
              legs_(model_, joints()),
              q_(nugus::SERVO_COUNT, 0.0),
              goal_(goal),
              outcome_(outcome) {
            arms();
            on<Trigger<StandInBall>>().then("ball", [this](const StandInBall& b) { ball_ = b.rBFf; });
            on<Trigger<StandInSelf>>().then("self", [this](const StandInSelf& s) { self_ = s.Hft; });
            on<Trigger<message::input::Sensors>>().then("play", [this](const message::input::Sensors& s) { tick(s); });
        }

        [[nodiscard]] Phase phase() const { return phase_; }

    private:
        static std::array<std::string_view, nugus::SERVO_COUNT> joints() {
            std::array<std::string_view, nugus::SERVO_COUNT> j{};
            for (std::size_t i = 0; i < nugus::SERVO_COUNT; ++i) {
                j[i] = nugus::SERVO_TABLE[i].joint;
            }
            return j;
        }
        void arms() {
            using nugus::ServoID;
            q_[nugus::index(ServoID::R_SHOULDER_PITCH)] = file_.shoulder_pitch;
            q_[nugus::index(ServoID::L_SHOULDER_PITCH)] = file_.shoulder_pitch;
            q_[nugus::index(ServoID::R_SHOULDER_ROLL)]  = -file_.shoulder_roll;
            q_[nugus::index(ServoID::L_SHOULDER_ROLL)]  = file_.shoulder_roll;
            q_[nugus::index(ServoID::R_ELBOW)]          = file_.elbow;
            q_[nugus::index(ServoID::L_ELBOW)]          = file_.elbow;
        }

        /// Walk command towards the kicking spot: turn to it and walk when far, side-step and turn to the goal near.
        Eigen::Vector3d approach(bool& arrived) {
            const Eigen::Vector2d to_goal = (goal_ - ball_.head<2>()).normalized();
            const double heading          = std::atan2(to_goal.y(), to_goal.x());
            const Eigen::Matrix2d R       = Eigen::Rotation2Dd(heading).toRotationMatrix();
            // the ball 0.22 m in front of the kicking sole, which sits 0.14 m beside the torso
            const double side          = kick_left_ ? 0.14 : -0.14;
            const Eigen::Vector2d spot = ball_.head<2>() - R * Eigen::Vector2d(0.22, side);
            const Eigen::Vector2d here = self_.translation().head<2>();
            const double yaw           = math::yaw_of(self_.linear());
            const Eigen::Vector2d e    = Eigen::Rotation2Dd(-yaw).toRotationMatrix() * (spot - here);
            const double turn          = math::wrap_angle(heading - yaw);
            arrived                    = e.norm() < 0.03 && std::abs(turn) < 0.06;
            if (e.norm() > 0.6) {
                // far: face the spot and walk
                const double bearing = std::atan2(e.y(), e.x());
                const double vx      = std::abs(bearing) < 0.5 ? std::min(0.3, 0.5 * e.norm()) : 0.0;
                return {vx, 0.0, std::clamp(1.2 * bearing, -0.5, 0.5)};
            }
            return {std::clamp(0.8 * e.x(), -0.12, 0.15),
                    std::clamp(0.8 * e.y(), -0.08, 0.08),
                    std::clamp(1.2 * turn, -0.4, 0.4)};
        }

        void tick(const message::input::Sensors& s) {
            const double dt = 0.01;
            time_ += dt;
            // bookkeeping: path length (sampled every 0.5 s so the sway of each step does not count) and falls
            const Eigen::Vector2d here = self_.translation().head<2>();
            if (++ticks_ % 50 == 0) {
                outcome_.walked += ticks_ > 50 ? (here - last_).norm() : 0.0;
                last_ = here;
            }
            const bool down = self_.linear()(2, 2) < 0.7;
            if (down && !was_down_) {
                ++outcome_.falls;
                log<WARN>("the robot fell at", time_, "s");
            }
            was_down_ = down;
            (void)s;

            Eigen::Vector3d command = Eigen::Vector3d::Zero();
            switch (phase_) {
                case Phase::STAND:
                    if (time_ > 1.0) {
                        // the foot on the ball's side of the line to the goal kicks
                        const Eigen::Vector2d to_ball = ball_.head<2>() - here;
                        const Eigen::Vector2d to_goal = goal_ - ball_.head<2>();
                        kick_left_                    = to_goal.x() * to_ball.y() - to_goal.y() * to_ball.x() < 0.0;
                        log<INFO>("walking to the ball",
                                  to_ball.norm(),
                                  "m away, kicking with the",
                                  kick_left_ ? "left" : "right",
                                  "foot");
                        phase_ = Phase::APPROACH;
                    }
                    break;
                case Phase::APPROACH: {
                    bool arrived = false;
                    command      = approach(arrived);
                    if (arrived) {
                        log<INFO>("at the ball after", time_, "s; stopping");
                        phase_ = Phase::SETTLE;
                    }
                    break;
                }
                case Phase::SETTLE:
                    // the kick waits for the walk to finish its step and stand still (the soft transition)
                    if (walk_.state() == walk::WalkState::STOPPED && limiter_.command().isZero()) {
                        bool arrived = false;
                        (void)approach(arrived);
                        if (!arrived && ++retries_ < 5) {
                            phase_ = Phase::APPROACH;
                            break;
                        }
                        std::array<std::string_view, nugus::SERVO_COUNT> names{};
                        for (std::size_t i = 0; i < names.size(); ++i) {
                            names[i] = nugus::SERVO_TABLE[i].name;
                        }
                        const auto script = script::load_script(
                            SOURCE / "robot/nugus/scripts" / (kick_left_ ? "KickLeft.yaml" : "KickRight.yaml"), names);
                        kick_.emplace(script, q_);
                        kick_start_          = time_;
                        outcome_.kick_time   = time_;
                        outcome_.ball_before = ball_;
                        log<INFO>("kicking (", script.name, ")");
                        phase_ = Phase::KICK;
                    }
                    break;
                case Phase::KICK:
                    if (kick_->finished(time_ - kick_start_)) {
                        outcome_.kicked = true;
                        phase_          = Phase::WATCH;
                    }
                    break;
                case Phase::WATCH:
                    if (time_ - kick_start_ > kick_->duration() + 4.0) {
                        const Eigen::Vector2d moved = (ball_ - outcome_.ball_before).head<2>();
                        const Eigen::Vector2d aim   = goal_ - outcome_.ball_before.head<2>();
                        outcome_.ball_travel        = moved.norm();
                        outcome_.ball_aim_error =
                            std::abs(math::wrap_angle(std::atan2(moved.y(), moved.x()) - std::atan2(aim.y(), aim.x())));
                        phase_ = Phase::DONE;
                    }
                    break;
                case Phase::DONE:
                    break;
            }

            // joint targets: the script while kicking, else the walk through the leg IK
            if (phase_ == Phase::KICK || phase_ == Phase::WATCH || phase_ == Phase::DONE) {
                std::vector<script::Setpoint> sp(nugus::SERVO_COUNT);
                kick_->sample(time_ - kick_start_, sp);
                for (std::size_t i = 0; i < sp.size(); ++i) {
                    if (sp[i].active) {
                        q_[i] = sp[i].position;
                    }
                }
            } else {
                walk_.update(dt, limiter_.update(dt, command));
                legs_.solve(walk_.foot_pose(walk::Side::LEFT), walk_.foot_pose(walk::Side::RIGHT), q_);
            }
            auto targets  = std::make_unique<message::platform::ServoTargets>();
            targets->time = s.timestamp;
            for (std::size_t i = 0; i < q_.size(); ++i) {
                targets->targets.push_back({static_cast<int>(i), q_[i], 1.0, true});
            }
            emit(std::move(targets));
        }

        WalkFile file_;
        kinematics::RobotModel model_;
        walk::WalkGenerator walk_;
        walk::VelocityLimiter limiter_;
        walk::LegSolver legs_;
        std::vector<double> q_;
        Eigen::Vector2d goal_;
        Outcome& outcome_;
        Phase phase_            = Phase::STAND;
        double time_            = 0.0;
        Eigen::Vector3d ball_   = Eigen::Vector3d::Zero();
        Eigen::Isometry3d self_ = Eigen::Isometry3d::Identity();
        Eigen::Vector2d last_   = Eigen::Vector2d::Zero();
        bool was_down_          = false;
        bool kick_left_         = false;
        int retries_            = 0;
        long ticks_             = 0;
        std::optional<script::Timeline> kick_;
        double kick_start_ = 0.0;
    };

    /// The config folders of the modules the demo installs; each module's file is read from its own folder.
    std::vector<std::filesystem::path> config_search_path() {
        return {SOURCE / "module/platform/Simulator/config", SOURCE / "module/input/SensorFilter/config"};
    }

    int run(int argc, char** argv) {
        std::string video;
        for (int i = 1; i < argc; ++i) {
            if (std::strcmp(argv[i], "--video") == 0 && i + 1 < argc) {
                video = argv[++i];
            } else {
                std::cerr << "usage: demo [--video out.mp4]\n";
                return 2;
            }
        }
        // the world: the robot 3 m from the ball, facing away from it; the opponent goal is at -x
        const Eigen::Vector2d ball(-1.0, 1.0);
        const Eigen::Vector2d goal(-4.5, 0.0);
        sim::WorldDescription w;
        w.robot = sim::nugus_robot();
        std::vector<double> stand(nugus::SERVO_COUNT, 0.0);
        {
            const auto file  = config::read_file<WalkFile>(SOURCE / "module/skill/Walk/config/Walk.yaml");
            const auto model = kinematics::parse_urdf_file(nugus::robot_files().urdf);
            walk::WalkGenerator g(file.walk);
            walk::LegSolver legs(model, [] {
                std::array<std::string_view, nugus::SERVO_COUNT> j{};
                for (std::size_t i = 0; i < nugus::SERVO_COUNT; ++i) {
                    j[i] = nugus::SERVO_TABLE[i].joint;
                }
                return j;
            }());
            legs.solve(g.foot_pose(walk::Side::LEFT), g.foot_pose(walk::Side::RIGHT), stand);
            stand[0] = stand[1] = file.shoulder_pitch;
            stand[2]            = -file.shoulder_roll;
            stand[3]            = file.shoulder_roll;
            stand[4] = stand[5] = file.elbow;
        }
        const Eigen::Vector2d start = ball + Eigen::Vector2d(2.6, -1.5);  // 3.0 m away
        w.robots.push_back(
            {"red1_", sim::Team::RED, Eigen::Vector3d(start.x(), start.y(), std::numbers::pi / 2), stand});
        w.ball_position = Eigen::Vector3d(ball.x(), ball.y(), w.ball.radius);
        sim::World world(w);
        std::unique_ptr<sim::Renderer> renderer;
        FILE* ffmpeg = nullptr;
        if (!video.empty()) {
            renderer              = std::make_unique<sim::Renderer>(world);
            const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                                    std::to_string(w.overview_width) + "x" + std::to_string(w.overview_height) +
                                    " -r 25 -i - -pix_fmt yuv420p '" + video + "'";
            ffmpeg = popen(cmd.c_str(), "w");
            if (ffmpeg == nullptr) {
                std::cerr << "demo: cannot start ffmpeg for " << video << "\n";
                return 1;
            }
        }

        PowerPlant plant(PowerPlant::stepped());
        auto& configuration = plant.extension<ConfigurationService>();
        configuration.set_layers(ConfigurationLayers{config_search_path().front(), "sim", "", "demo"});
        configuration.set_search_path(config_search_path());
        plant.install<ConsoleLogHandler>();
        Outcome outcome;
        plant.install<module::platform::Simulator>(world, 0, nullptr);
        plant.install<module::input::SensorFilter>();
        plant.install<GroundTruthStandIn>();
        auto& play = plant.install<DemoPlay>(goal, outcome);
        plant.start();

        module::platform::Lockstep lockstep(world);
        lockstep.add(plant);
        int frame          = 0;
        const double limit = 120.0;
        while (play.phase() != DemoPlay::Phase::DONE && world.time() < limit) {
            lockstep.step();
            if (ffmpeg != nullptr && world.time() >= frame / 25.0) {
                const sim::CameraFrame f = renderer->render_overview();
                std::fwrite(f.rgb.data(), 1, f.rgb.size(), ffmpeg);
                ++frame;
            }
        }
        if (ffmpeg != nullptr) {
            pclose(ffmpeg);
        }
        plant.shutdown();

        std::printf("demo: %s\n",
                    outcome.kicked ? "stood, walked to the ball, faced the goal and kicked" : "did not get to kick");
        std::printf("  distance walked: %.2f m\n", outcome.walked);
        std::printf("  falls:           %d\n", outcome.falls);
        std::printf("  ball travel:     %.2f m, %.0f deg off the line to the goal centre\n",
                    outcome.ball_travel,
                    outcome.ball_aim_error * 180.0 / std::numbers::pi);
        std::printf("  time to kick:    %.1f s (simulated), total %.1f s\n", outcome.kick_time, world.time());
        if (!video.empty()) {
            std::printf("  video:           %s (%d frames)\n", video.c_str(), frame);
        }
        return outcome.kicked && outcome.falls == 0 ? 0 : 1;
    }

}  // namespace kestrel::demo

int main(int argc, char** argv) {
    try {
        return kestrel::demo::run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "demo: " << e.what() << "\n";
        return 1;
    }
}
