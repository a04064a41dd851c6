// SPDX-License-Identifier: MIT
// The robot demo: one NUgus in the simulated field stands, walks to a ball 3 m away, turns to face the opponent
// goal, kicks, and prints what happened. The play is strategy/WalkToBallAndKick, which drives the Walk, Kick and
// Look skills through the Director; they reach the simulated servos through actuation/Servos and Servo. The ball's
// and the robot's own position come from the simulator's ground truth through GroundTruthStandIn (until vision and
// localisation exist). `--video out.mp4` records the overview camera through ffmpeg.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include "DemoJudge.hpp"
#include "GroundTruthStandIn.hpp"
#include "HeadIK.hpp"
#include "Kick.hpp"
#include "Lockstep.hpp"
#include "Look.hpp"
#include "SensorFilter.hpp"
#include "Servos.hpp"
#include "Simulator.hpp"
#include "Walk.hpp"
#include "WalkToBallAndKick.hpp"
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
#include "kestrel/sim/Renderer.hpp"
#include "kestrel/walk/LegSolver.hpp"
#include "kestrel/walk/WalkConfig_config.hpp"
#include "kestrel/walk/WalkGenerator.hpp"

namespace kestrel::demo {

    const std::filesystem::path SOURCE = KESTREL_SOURCE_DIR;

    /// The demo's root task: stand for a second, then the play; watch the ball after it.
    struct DemoTask {};

    /// Runs the demo through the Director: a `DemoTask` root whose provider stands (a walk at zero velocity) for 1 s
    /// and then asks strategy/WalkToBallAndKick to kick towards the goal; when that is Done it lets go of the robot
    /// and watches the ball for 4 s. What happened is measured by DemoJudge, from the simulator's truth.
    class Demo : public director::BehaviourReactor {
    public:
        Demo(Environment env, const Eigen::Vector2d& goal, Outcome& outcome) : BehaviourReactor(std::move(env)) {
            on<Startup>().then([this] { emit<Task>(std::make_unique<DemoTask>()); });
            on<Provide<DemoTask>, Uses<message::strategy::WalkToBallAndKick>, Every<10, Per<std::chrono::seconds>>>()
                .then("demo",
                      [this, goal, &outcome](
                          const DemoTask&, RunReason, const Uses<message::strategy::WalkToBallAndKick>& play) {
                          const double t = seconds();
                          if (play.done && !outcome.kicked) {
                              outcome.kicked = true;
                              done_at_       = t;
                          }
                          if (outcome.kicked) {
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
                SOURCE / "module/skill/Walk/config",
                SOURCE / "module/strategy/WalkToBallAndKick/config"};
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
        // each module's file comes from the first search-path folder holding it (the layers' root is unused then)
        configuration.set_layers(ConfigurationLayers{{}, "sim", "", "demo"});
        configuration.set_search_path(config_search_path());
        plant.install<ConsoleLogHandler>();
        Outcome outcome;
        plant.install<director::Director>();
        plant.install<module::platform::Simulator>(world, 0, nullptr);
        plant.install<module::input::SensorFilter>();
        plant.install<GroundTruthStandIn>();
        plant.install<module::actuation::Servos>();  // with the single servos
        plant.install<module::skill::Walk>();
        plant.install<module::skill::Kick>();
        plant.install<module::actuation::HeadIK>();
        plant.install<module::skill::Look>();
        plant.install<module::strategy::WalkToBallAndKick>();
        plant.install<Demo>(goal, outcome);
        plant.install<DemoJudge>(goal, outcome);
        plant.start();

        module::platform::Lockstep lockstep(world);
        lockstep.add(plant);
        int frame          = 0;
        const double limit = 120.0;
        while (!outcome.finished && world.time() < limit) {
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
        std::printf("  time to kick:    %.1f s until the ball was struck (simulated), total %.1f s\n",
                    outcome.kick_time,
                    world.time());
        if (!video.empty()) {
            std::printf("  video:           %s (%d frames)\n", video.c_str(), frame);
        }
        return outcome.kicked && outcome.struck && outcome.falls == 0 ? 0 : 1;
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
