// SPDX-License-Identifier: MIT
#pragma once
// The kick's stack on the simulated NUgus (also for the walk-kick test), and one kick through the Director for the
// placement tests: the robot stands (a Walk task at zero velocity), the ball is put at a given place in front of a
// sole, a Kick task outranking the walk kicks it.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "Kick.hpp"
#include "Lockstep.hpp"
#include "SensorFilter.hpp"
#include "Servos.hpp"
#include "Simulator.hpp"
#include "Walk.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/SimRobot.hpp"

namespace kestrel::module::skill::test {

    /// Where the ball lies before the kick: `forward` m ahead of the kicking sole's origin along the sole's x, `left`
    /// m to its left (the scripts' nominal ball is forward 0.22, left 0).
    struct Placement {
        bool left_foot = false;
        double forward = 0.22;  ///< m
        double left    = 0.0;   ///< m
    };

    /// What happened.
    struct KickOutcome {
        Eigen::Vector2d moved = Eigen::Vector2d::Zero();  ///< (m) ball travel in the torso frame at the kick
        bool fell             = false;                    ///< the torso tipped past 45 deg at any time
        bool kicked           = false;                    ///< the Kick skill started a kick ("kicking with" logged)
    };

    /// Stands (a walk task at zero velocity), puts the ball in place at 1.5 s and emits the kick task.
    class KickPlay : public director::BehaviourReactor {
    public:
        KickPlay(Environment env, sim::World& world, Placement p, bool& kicked) : BehaviourReactor(std::move(env)) {
            on<Startup>().then([this] { emit<Task>(std::make_unique<message::motion::Walk>(), 10); });
            on<Trigger<message::platform::RawSensors>>().then(
                [this, &world, p](const message::platform::RawSensors& s) {
                    if (placed_ || s.timestamp < Clock::time_point(std::chrono::milliseconds(1500))) {
                        return;
                    }
                    placed_                      = true;
                    const Eigen::Isometry3d sole = world.Hfs(0)[p.left_foot ? 0 : 1];
                    Eigen::Vector3d rBFf         = sole * Eigen::Vector3d(p.forward, p.left, 0.0);
                    rBFf.z()                     = world.description().ball.radius;
                    world.place_ball(rBFf);
                    // the kick task says where the ball is, in the torso frame (as the play does)
                    auto kick  = std::make_unique<message::motion::Kick>();
                    kick->rBTt = world.Hft(0).inverse() * rBFf;
                    emit<Task>(std::move(kick), 20);
                });
            on<Trigger<LogMessage>>().then(
                [&kicked](const LogMessage& m) { kicked = kicked || m.text.rfind("kicking with", 0) == 0; });
        }

    private:
        bool placed_ = false;
    };

    /// The kick's stack on a stepped plant over `world`: Director, Simulator, SensorFilter, Servos, Walk and Kick,
    /// each module's config read from its own folder.
    inline void install_kick_stack(PowerPlant& plant, sim::World& world) {
        const std::filesystem::path source(KESTREL_SOURCE_DIR);
        auto& configuration = plant.extension<ConfigurationService>();
        configuration.set_layers(ConfigurationLayers{{}, "", "", "", std::chrono::milliseconds(200)});
        configuration.set_search_path({source / "module/platform/Simulator/config",
                                       source / "module/input/SensorFilter/config",
                                       source / "module/skill/Walk/config"});
        plant.install<director::Director>();
        plant.install<platform::Simulator>(world, 0, nullptr);
        plant.install<input::SensorFilter>();
        plant.install<actuation::Servos>();
        plant.install<Walk>();
        plant.install<Kick>();
    }

    inline KickOutcome kick_from(const Placement& p, std::uint64_t seed) {
        sim::WorldDescription w;
        w.seed  = seed;
        w.robot = nugus::sim_robot();
        w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(-2.0, 0.0, 0.0), nugus::stand_pose()});
        w.ball_position = Eigen::Vector3d(3.0, 2.5, w.ball.radius);
        sim::World world(w);

        PowerPlant plant(PowerPlant::stepped());
        install_kick_stack(plant, world);
        bool kicked = false;
        plant.install<KickPlay>(world, p, kicked);
        plant.start();
        platform::Lockstep lockstep(world);
        lockstep.add(plant);

        KickOutcome out;
        lockstep.run_for(1.5);
        lockstep.run_for(0.02);  // the ball is placed and the kick task emitted
        const Eigen::Isometry3d Hft = world.Hft(0);
        const Eigen::Vector3d start = world.rBFf();
        for (int k = 0; k < 800; ++k) {
            lockstep.run_for(0.01);
            out.fell = out.fell || world.Hft(0).linear()(2, 2) < 0.7;
        }
        out.moved  = (Hft.linear().transpose() * (world.rBFf() - start)).head<2>();
        out.kicked = kicked;
        return out;
    }

}  // namespace kestrel::module::skill::test
