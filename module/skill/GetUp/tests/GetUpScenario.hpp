// SPDX-License-Identifier: MIT
#pragma once
// The get-up scenario of GetUp_test: lay the simulated NUgus down, run GetUp through the Director, measure.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "GetUp.hpp"
#include "Lockstep.hpp"
#include "Script.hpp"
#include "SensorFilter.hpp"
#include "Servos.hpp"
#include "Simulator.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/message/behaviour.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/nugus/SimRobot.hpp"
#include "kestrel/script/Script_config.hpp"
#include "kestrel/sim/RobotSpec.hpp"
#include "kestrel/sim/World.hpp"

namespace kestrel::module::skill::test {

    using namespace std::chrono_literals;

    enum class Lying { FRONT, BACK, LEFT_SIDE, RIGHT_SIDE };

    inline std::string_view name(Lying l) {
        switch (l) {
            case Lying::FRONT:
                return "Front";
            case Lying::BACK:
                return "Back";
            case Lying::LEFT_SIDE:
                return "LeftSide";
            case Lying::RIGHT_SIDE:
                return "RightSide";
        }
        return "?";
    }

    /// The shipped scripts.
    inline std::filesystem::path default_scripts() {
        return std::filesystem::path(KESTREL_SOURCE_DIR) / "robot/nugus/scripts";
    }

    /// s, length of a script in `scripts` (the shipped ones by default).
    inline double script_length(const std::string& script, const std::filesystem::path& scripts = default_scripts()) {
        return script::load_script(scripts / (script + ".yaml"), nugus::SERVO_NAMES).duration();
    }

    /// The scripts GetUp should play for each case, in order.
    inline std::vector<std::string> scripts_for(Lying l) {
        switch (l) {
            case Lying::FRONT:
                return {"StandUpFront"};
            case Lying::BACK:
                return {"StandUpBack"};
            default:
                return {"RollSideToBack", "StandUpBack"};
        }
    }

    /// Emits the GetUp root task once the sensor filter has settled, and writes down the Stability states and the
    /// scripts played (from actuation/Script's log), with their times.
    class Faller : public director::BehaviourReactor {
    public:
        Faller(Environment env, std::vector<std::string>& stability, std::vector<std::string>& events)
            : BehaviourReactor(std::move(env)) {
            on<Trigger<message::input::Sensors>>().then([this](const message::input::Sensors& s) {
                measured = s.stability;
                Rwt      = s.Htw.inverse().linear();
                feet     = {s.feet[0].down, s.feet[1].down};
            });
            on<Trigger<message::platform::RawSensors>>().then([this](const message::platform::RawSensors& s) {
                if (!asked_ && s.timestamp >= Clock::time_point(START)) {
                    asked_ = true;
                    emit<Task>(std::make_unique<message::motion::GetUp>(), 10);
                }
            });
            on<Trigger<message::behaviour::Stability>>().then(
                [this, &stability, &events](const message::behaviour::Stability& s) {
                    stability.emplace_back(message::behaviour::to_string(s));
                    events.push_back("stability " + stability.back() + " at " + seconds());
                });
            on<Trigger<LogMessage>>().then([this, &events](const LogMessage& m) {
                if (m.text.rfind("playing ", 0) == 0) {
                    events.push_back("play " + m.text.substr(8, m.text.find(' ', 8) - 8) + " at " + seconds());
                }
                // GetUp's verdicts: Done once standing is measured, or out of attempts
                if (m.text.rfind("standing, measured", 0) == 0) {
                    events.push_back("done at " + seconds());
                }
                if (m.text.rfind("not standing after", 0) == 0) {
                    events.push_back("gave up at " + seconds());
                }
            });
        }
        static constexpr auto START = 500ms;  ///< when the task is given (the robot lies still until then)
        /// the robot's own view, for the trace: the measured stance, the attitude estimate, the feet
        message::behaviour::Stability measured;
        Eigen::Matrix3d Rwt = Eigen::Matrix3d::Identity();
        std::array<bool, 2> feet{};

    private:
        std::string seconds() const {
            std::ostringstream s;
            s << std::chrono::duration<double>(powerplant.clock().now() - Clock::time_point(START)).count();
            return s.str();
        }
        bool asked_ = false;
    };

    /// the config folders of the modules the scenario installs, read in place through the search path
    inline std::vector<std::filesystem::path> config_folders() {
        const std::filesystem::path source(KESTREL_SOURCE_DIR);
        return {source / "module/platform/Simulator/config", source / "module/input/SensorFilter/config"};
    }

    struct Outcome {
        bool stood      = false;  ///< upright at the deadline and still upright 1 s later
        double deadline = 0.0;    ///< s after the task: the scripts' length + 1 s
        double z        = 0.0;    ///< m, torso height at the deadline
        double zz       = 0.0;    ///< world z of the torso z axis at the deadline (1 = upright)
        double z_after  = 0.0;    ///< m, 1 s later
        double zz_after = 0.0;
        std::vector<std::string> stability;  ///< Stability states emitted, in order
        std::vector<std::string> events;     ///< "stability X at t", "play Script at t" (t: s after the task)
        std::vector<std::string> trace;      ///< every 0.25 s: torso height and the world z of its x, y, z axes
    };

    /// Lays the NUgus down (seeded heading, tilt and joint pose; the seed also draws the robot's sensor noise and
    /// variations), runs GetUp with the scripts in `scripts` (the shipped ones by default) and measures the ground
    /// truth. `servo_strength` scales every servo's torque limit (below 1: a robot too weak to get up); `extra` s
    /// are simulated after the deadline before the final measurement.
    inline Outcome get_up(Lying lying,
                          std::uint64_t seed,
                          const std::filesystem::path& scripts = default_scripts(),
                          double servo_strength                = 1.0,
                          double extra                         = 0.0) {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1.0, 1.0);

        // lying pose: front = torso x down, back = x up, left side = y down, right side = y up
        Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
        switch (lying) {
            case Lying::FRONT:
                R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
                break;
            case Lying::BACK:
                R = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
                break;
            case Lying::LEFT_SIDE:
                R = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
                break;
            case Lying::RIGHT_SIDE:
                R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
                break;
        }
        Eigen::Isometry3d Hft = Eigen::Isometry3d::Identity();
        Hft.linear()          = (Eigen::AngleAxisd(M_PI * u(rng), Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(0.15 * u(rng), Eigen::Vector3d::UnitX()) *
                        Eigen::AngleAxisd(0.15 * u(rng), Eigen::Vector3d::UnitY()))
                           .toRotationMatrix() *
                       R;
        Hft.translation() = Eigen::Vector3d(-1.0, -2.2, 0.15);
        std::vector<double> q(nugus::SERVO_COUNT, 0.0);
        q[nugus::index(nugus::ServoID::R_SHOULDER_PITCH)] = 1.7;
        q[nugus::index(nugus::ServoID::L_SHOULDER_PITCH)] = 1.7;
        for (double& a : q) {
            a += 0.1 * u(rng);
        }

        sim::WorldDescription w;
        w.robot = nugus::sim_robot();
        for (auto& servo : w.robot.servos) {
            servo.parameters.force_limit *= servo_strength;
        }
        w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-1.0, -2.2, 0.0), q});
        w.ball_position = Eigen::Vector3d(0.0, 2.5, w.ball.radius);
        w.seed          = seed;
        sim::World world(w);
        world.place_robot(0, Hft, q);

        Outcome out;
        PowerPlant plant(PowerPlant::stepped());
        const auto configs  = config_folders();
        auto& configuration = plant.extension<ConfigurationService>();
        configuration.set_layers(ConfigurationLayers{configs.front(), "", "", "", 200ms});
        configuration.set_search_path(configs);
        plant.install<director::Director>();
        plant.install<platform::Simulator>(world, 0, nullptr);
        plant.install<input::SensorFilter>();
        plant.install<actuation::Servos>();
        plant.install<actuation::Script>(scripts);
        plant.install<GetUp>();
        auto& faller = plant.install<Faller>(out.stability, out.events);
        plant.start();
        // until the task arrives nobody commands the servos: hold the lying pose
        world.set_servo_positions(0, q);
        platform::Lockstep lockstep(world);
        lockstep.add(plant);

        for (const std::string& s : scripts_for(lying)) {
            out.deadline += script_length(s, scripts);
        }
        out.deadline += 1.0 + extra;
        lockstep.run_for(std::chrono::duration<double>(Faller::START).count());
        for (double t = 0.0; t < out.deadline - 1e-9;) {
            const double dt = std::min(0.25, out.deadline - t);
            lockstep.run_for(dt);
            t += dt;
            const Eigen::Isometry3d H = world.Hft(0);
            std::ostringstream line;
            line << "t " << t << ": torso " << H.translation().z() << " m, axes up x " << H.linear()(2, 0) << " y "
                 << H.linear()(2, 1) << " z " << H.linear()(2, 2);
            // where the soles are relative to the torso (along the ground, in the torso's heading) and how flat
            const auto soles              = world.Hfs(0);
            const Eigen::Vector2d forward = Eigen::Vector2d(H.linear()(0, 2), H.linear()(1, 2)).normalized();
            for (const auto& Hfs : soles) {
                const Eigen::Vector3d d = Hfs.translation() - H.translation();
                line << "; sole " << forward.dot(d.head<2>()) << " ahead " << Hfs.translation().z() << " up, flat "
                     << Hfs.linear()(2, 2);
            }
            // the right arm's and leg's pitch joints as they are (not as commanded)
            const std::vector<double> joints = world.joint_positions(0);
            line << "; right sp el hp kn ap";
            for (const auto id : {nugus::ServoID::R_SHOULDER_PITCH,
                                  nugus::ServoID::R_ELBOW,
                                  nugus::ServoID::R_HIP_PITCH,
                                  nugus::ServoID::R_KNEE,
                                  nugus::ServoID::R_ANKLE_PITCH}) {
                line << " " << std::round(joints[nugus::index(id)] * 100.0) / 100.0;
            }
            line << "; measured " << message::behaviour::to_string(faller.measured) << " est up z " << faller.Rwt(2, 2)
                 << " feet " << faller.feet[0] << faller.feet[1];
            line << "; on the floor:";
            // what carries the robot: the geoms touching the floor with their load
            for (const sim::Contact& c : world.contacts()) {
                const std::string& other = c.geom1 == "floor" ? c.geom2 : c.geom1;
                if ((c.geom1 == "floor" || c.geom2 == "floor") && other != "ball" && c.normal_force > 1.0) {
                    line << " " << other.substr(other.find('_') + 1) << " " << static_cast<int>(c.normal_force) << "N";
                }
            }
            out.trace.push_back(line.str());
        }
        const Eigen::Isometry3d at = world.Hft(0);
        out.z                      = at.translation().z();
        out.zz                     = at.linear()(2, 2);
        lockstep.run_for(1.0);
        const Eigen::Isometry3d later = world.Hft(0);
        out.z_after                   = later.translation().z();
        out.zz_after                  = later.linear()(2, 2);
        out.stood                     = out.zz > 0.9 && out.z > 0.38 && out.zz_after > 0.9 && out.z_after > 0.38;
        return out;
    }

    inline std::string describe(Lying lying, std::uint64_t seed, const Outcome& o) {
        std::ostringstream s;
        s << name(lying) << " seed " << seed << ": " << (o.stood ? "stood" : "did not stand") << " (at " << o.deadline
          << " s: torso " << o.z << " m high, z axis up " << o.zz << "; 1 s later " << o.z_after << " m, " << o.zz_after
          << ");";
        for (const auto& e : o.events) {
            s << "\n  " << e;
        }
        if (!o.stood) {
            for (const auto& e : o.trace) {
                s << "\n    " << e;
            }
        }
        return s.str();
    }

}  // namespace kestrel::module::skill::test
