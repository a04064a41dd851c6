// SPDX-License-Identifier: MIT
#include "Look.hpp"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "HeadIK.hpp"
#include "Lockstep.hpp"
#include "Servos.hpp"
#include "Simulator.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/nugus/SimRobot.hpp"

namespace kestrel::module::skill {
    namespace {

        using namespace std::chrono_literals;

        /// Emits one Look root task at start-up.
        class Asker : public director::BehaviourReactor {
        public:
            Asker(Environment env, message::motion::Look look) : BehaviourReactor(std::move(env)) {
                on<Startup>().then([this, look] { emit<Task>(std::make_unique<message::motion::Look>(look)); });
            }
        };

        /// Angle (rad) between the true head camera's optical axis and the direction to a field point.
        double pointing_error(const sim::World& world, const Eigen::Vector3d& rPFf) {
            const Eigen::Isometry3d Hfc = world.Hfc(0);
            const Eigen::Vector3d axis  = Hfc.linear().col(0);
            const Eigen::Vector3d to    = (rPFf - Hfc.translation()).normalized();
            return std::acos(std::clamp(axis.dot(to), -1.0, 1.0));
        }

        TEST(Look, PointsTheCameraAtAPoint) {
            sim::WorldDescription w;
            w.robot = nugus::sim_robot();
            w.robots.push_back({"red1_", sim::Team::RED, Eigen::Vector3d(0.0, 0.0, 0.0), nugus::stand_pose()});
            sim::World world(w);
            // a point on the ground 1.5 m ahead and 0.8 m to the left of the standing robot, in its torso frame
            world.sync();
            const Eigen::Isometry3d Hft = world.Hft(0);
            const Eigen::Vector3d rPFf(1.5, 0.8, 0.0);
            message::motion::Look look;
            look.target   = Hft.inverse() * rPFf;
            look.is_point = true;

            PowerPlant plant(PowerPlant::stepped());
            plant.extension<ConfigurationService>().set_layers(ConfigurationLayers{
                std::filesystem::path(KESTREL_SOURCE_DIR) / "module/platform/Simulator/config", "", "", "", 200ms});
            plant.install<director::Director>();
            plant.install<platform::Simulator>(world, 0, nullptr);
            plant.install<actuation::Servos>();
            plant.install<actuation::HeadIK>();
            plant.install<Look>();
            plant.install<Asker>(look);
            EXPECT_GT(pointing_error(world, rPFf), 0.3);  // the head starts straight ahead
            plant.start();
            platform::Lockstep lockstep(world);
            lockstep.add(plant);
            lockstep.run_for(1.5);
            // the camera now looks at the point (the torso may sway a little on its PD servos)
            EXPECT_LT(pointing_error(world, rPFf), 0.035);
        }

    }  // namespace
}  // namespace kestrel::module::skill
