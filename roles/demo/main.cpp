// SPDX-License-Identifier: MIT
// The robot demo: one NUgus in the simulated field stands, walks to a ball 3 m away, turns to face the opponent
// goal, kicks, and prints what happened. The play is strategy/WalkToBallAndKick, which drives the Walk, Kick and
// Look skills through the Director; they reach the simulated servos through actuation/Servos and Servo. The ball's
// and the robot's own position come from the simulator's ground truth through GroundTruthStandIn (until vision and
// localisation exist). `--video out.mp4` records the overview camera through ffmpeg. The headline and the exit status
// follow what the judge measured: "kicked" (status 0) only when the ball was struck and travelled, without a fall.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include "DemoJudge.hpp"
#include "DemoVerdict.hpp"
#include "GroundTruthStandIn.hpp"
#include "HeadIK.hpp"
#include "Kick.hpp"
#include "Lockstep.hpp"
#include "Look.hpp"
#include "SafetyMonitor.hpp"
#include "Script.hpp"
#include "SensorFilter.hpp"
#include "ServoHealth.hpp"
#include "Servos.hpp"
#include "Simulator.hpp"
#include "Walk.hpp"
#include "WalkToBallAndKick.hpp"
#include "kestrel/cli/Parser.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/director/Behaviour.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/framework/ConsoleLogHandler.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/math/Rotation.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/message/strategy.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/nugus/SimRobot.hpp"
#include "kestrel/process/VideoEncoder.hpp"
#include "kestrel/sim/Error.hpp"
#include "kestrel/sim/Renderer.hpp"
#include "kestrel/walk/LegSolver.hpp"
#include "kestrel/walk/WalkConfig_config.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::demo {

    const std::filesystem::path SOURCE = KESTREL_SOURCE_DIR;

    /// The demo's root task: stand for a second, then the play; watch the ball after it.
    struct DemoTask {};

    /// s, the default and the largest limit of simulated time (the play strikes the ball at about 17 s)
    constexpr double DEFAULT_TIME_LIMIT = 120.0;
    constexpr double MAX_TIME_LIMIT     = 600.0;
    /// Hz, frames of the recorded video
    constexpr double VIDEO_FPS = 25.0;

    /// Runs the demo through the Director: a `DemoTask` root whose provider stands (a walk at zero velocity) for 1 s
    /// and then asks strategy/WalkToBallAndKick to kick towards the goal; when that is Done it lets go of the robot
    /// and watches the ball for 4 s. What happened is measured by DemoJudge, from the simulator's truth.
    class Demo : public director::BehaviourReactor {
    public:
        Demo(Environment env, const Eigen::Vector2d& goal, Outcome& outcome, PlayReport& report)
            : BehaviourReactor(std::move(env)) {
            on<Startup>().then([this] { emit<Task>(std::make_unique<DemoTask>()); });
            on<Provide<DemoTask>, Uses<message::strategy::WalkToBallAndKick>, Every<10, Per<std::chrono::seconds>>>()
                .then("demo",
                      [this, goal, &outcome, &report](
                          const DemoTask&, RunReason, const Uses<message::strategy::WalkToBallAndKick>& play) {
                          const double t = seconds();
                          if (play.done && !report.over) {
                              report.over    = true;
                              report.failed  = play.failed;
                              report.failure = play.failure;
                              outcome.kicked = !play.failed;
                              done_at_       = t;
                          }
                          if (report.over) {
                              // the play is over: nothing drives the robot, the servos hold the kick's last frame
                              outcome.finished = t > done_at_ + 4.0;
                              if (outcome.finished) {
                                  emit<Task>(std::make_unique<Done>());
                              }
                              return;
                          }
                          if (t < 1.0) {
                              emit<Task>(std::make_unique<message::motion::Walk>());
                              return;
                          }
                          // the play, asked for once
                          if (playing_) {
                              emit<Task>(std::make_unique<Continue>());
                              return;
                          }
                          playing_ = true;
                          emit<Task>(std::make_unique<message::strategy::WalkToBallAndKick>(
                              message::strategy::WalkToBallAndKick{goal}));
                      });
        }

    private:
        double seconds() const {
            return std::chrono::duration<double>(powerplant.clock().now().time_since_epoch()).count();
        }
        double done_at_ = 0.0;
        bool playing_   = false;
    };

    /// The config folders of the modules the demo installs; each module's file is read from its own folder.
    std::vector<std::filesystem::path> config_search_path() {
        return {SOURCE / "module/platform/Simulator/config",
                SOURCE / "module/input/SensorFilter/config",
                SOURCE / "module/input/ServoHealth/config",
                SOURCE / "module/skill/Walk/config",
                SOURCE / "module/strategy/WalkToBallAndKick/config",
                SOURCE / "module/strategy/SafetyMonitor/config"};
    }

    struct Options {
        std::filesystem::path video;
        double time_limit = DEFAULT_TIME_LIMIT;
    };

    int run(const Options& options) {
        // the world: the robot 3 m from the ball, facing away from it; the opponent goal is at -x
        const Eigen::Vector2d ball(-1.0, 1.0);
        const Eigen::Vector2d goal(-4.5, 0.0);
        sim::WorldDescription w;
        w.robot = nugus::sim_robot();
        std::vector<double> stand(nugus::SERVO_COUNT, 0.0);
        {
            const auto file =
                config::read_file<module::skill::WalkFileConfig>(SOURCE / "module/skill/Walk/config/Walk.yaml");
            const auto model = kinematics::parse_urdf_file(nugus::robot_files().urdf);
            walk::WalkGenerator g(file.walk);
            walk::LegSolver legs(model, nugus::SERVO_JOINTS);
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
        // the video: a failure to start is a warning now and an error after the results
        std::unique_ptr<sim::Renderer> renderer;
        std::unique_ptr<process::VideoEncoder> video;
        if (!options.video.empty()) {
            video =
                std::make_unique<process::VideoEncoder>(options.video, w.overview_width, w.overview_height, VIDEO_FPS);
            if (video->ok()) {
                renderer = std::make_unique<sim::Renderer>(world);
            } else {
                std::cerr << "demo: warning: " << video->error() << "; the run goes on without it\n";
            }
        }

        PowerPlant plant(PowerPlant::stepped());
        auto& configuration = plant.extension<ConfigurationService>();
        // each module's file comes from the first search-path folder holding it (the layers' root is unused then)
        configuration.set_layers(ConfigurationLayers{{}, "sim", "", "demo"});
        configuration.set_search_path(config_search_path());
        plant.install<ConsoleLogHandler>();
        // MuJoCo's warnings from here on are lines of the robot's log (before: stderr; never a MUJOCO_LOG.TXT)
        sim::set_mujoco_message_sink([&plant](const char* message) { plant.emit_log(WARN, INFO, "MuJoCo", message); });
        struct SinkReset {
            ~SinkReset() { sim::set_mujoco_message_sink({}); }
        } sink_reset;
        Outcome outcome;
        PlayReport report;
        plant.install<director::Director>();
        plant.install<module::platform::Simulator>(world, 0, nullptr);
        plant.install<module::input::SensorFilter>();
        plant.install<module::input::ServoHealth>();
        plant.install<GroundTruthStandIn>();
        plant.install<module::actuation::Servos>();  // with the single servos
        plant.install<module::actuation::Script>();
        plant.install<module::skill::Walk>();
        plant.install<module::skill::Kick>();
        plant.install<module::actuation::HeadIK>();
        plant.install<module::skill::Look>();
        plant.install<module::strategy::WalkToBallAndKick>();
        plant.install<module::strategy::SafetyMonitor>();  // a failing leg servo stops the play
        plant.install<Demo>(goal, outcome, report);
        plant.install<DemoJudge>(goal, outcome);
        plant.start();

        module::platform::Lockstep lockstep(world);
        lockstep.add(plant);
        int frame = 0;
        while (!outcome.finished && world.time() < options.time_limit) {
            lockstep.step();
            if (video && video->ok() && world.time() >= frame / VIDEO_FPS) {
                video->write(renderer->render_overview().rgb);
                ++frame;
            }
        }
        plant.shutdown();

        // the results first, whatever happened to the video
        const Verdict verdict = judge(outcome, report, options.time_limit);
        std::printf("demo: %s\n", verdict.headline.c_str());
        std::printf("  distance walked: %.2f m\n", outcome.walked);
        std::printf("  falls:           %d\n", outcome.falls);
        std::printf("  ball travel:     %.2f m, %.0f deg off the line to the goal centre\n",
                    outcome.ball_travel,
                    outcome.ball_aim_error * 180.0 / std::numbers::pi);
        if (outcome.struck) {
            std::printf("  time to kick:    %.1f s until the ball was struck (simulated), total %.1f s\n",
                        outcome.kick_time,
                        world.time());
        } else {
            std::printf("  time to kick:    the ball was not struck (simulated total %.1f s)\n", world.time());
        }
        int status = verdict.status;
        if (video && video->finish()) {
            std::printf("  video:           %s (%d frames)\n", options.video.c_str(), video->frames());
        } else if (video) {
            std::fflush(stdout);
            std::cerr << "demo: error: " << video->error() << "\n";
            status = cli::EXIT_FAILED;
        }
        return status;
    }

}  // namespace kestrel::demo

int main(int argc, char** argv) {
    using namespace kestrel;
    demo::Options options;
    cli::Parser parser("demo",
                       "A simulated NUgus stands, walks to a ball 3 m away, faces the goal and kicks; prints what "
                       "happened. Exit status 0 only when the ball was kicked without a fall.");
    parser.path("--video", options.video, cli::PathKind::OUTPUT_FILE, "record the overview camera through ffmpeg");
    parser
        .real("--time-limit",
              options.time_limit,
              cli::Range{0.0, demo::MAX_TIME_LIMIT, true, false},
              "s",
              "simulated time after which the demo gives up")
        .default_text("120");
    return cli::run_main(parser, argc, argv, [&] { return demo::run(options); });
}
