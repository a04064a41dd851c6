// SPDX-License-Identifier: MIT
// LegIK through the Director on a one-thread stepped plant: a parent asks for the soles where the Stand script's
// leg angles put them (forward kinematics of the NUgus URDF); the platform receives those twelve leg angles back,
// and nothing for the arms or head.
#include "LegIK.hpp"

#include <array>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "Servos.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/RobotModel.hpp"
#include "kestrel/kinematics/ServoMap.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/message/motion.hpp"
#include "kestrel/message/platform.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::module::actuation {
    namespace {

        using namespace std::chrono_literals;
        struct Root {};

        class Parent : public director::BehaviourReactor {
        public:
            Parent(Environment env, message::motion::LegIK legs) : BehaviourReactor(std::move(env)) {
                on<Startup>().then([this] { emit<Task>(std::make_unique<Root>(), 1); });
                on<Provide<Root>, Needs<message::motion::LegIK>>().then(
                    [this, legs](const Root&) { emit<Task>(std::make_unique<message::motion::LegIK>(legs)); });
            }
        };

        class Recorder : public Reactor {
        public:
            Recorder(Environment env, std::vector<message::platform::ServoTarget>& sent) : Reactor(std::move(env)) {
                on<Trigger<message::platform::ServoTargets>>().then([&sent](const message::platform::ServoTargets& t) {
                    sent.insert(sent.end(), t.targets.begin(), t.targets.end());
                });
            }
        };

        TEST(LegIK, SoleTargetsBecomeTheLegAnglesThatReachThem) {
            // the Stand script's legs (robot/nugus/scripts/Stand.yaml)
            std::vector<double> stand(nugus::SERVO_COUNT, 0.0);
            using nugus::ServoID;
            const std::array<std::pair<ServoID, double>, 12> legs{{{ServoID::R_HIP_YAW, -0.0690},
                                                                   {ServoID::L_HIP_YAW, 0.0690},
                                                                   {ServoID::R_HIP_ROLL, -0.2211},
                                                                   {ServoID::L_HIP_ROLL, 0.2211},
                                                                   {ServoID::R_HIP_PITCH, -1.0406},
                                                                   {ServoID::L_HIP_PITCH, -1.0406},
                                                                   {ServoID::R_KNEE, 1.2645},
                                                                   {ServoID::L_KNEE, 1.2645},
                                                                   {ServoID::R_ANKLE_PITCH, -0.5293},
                                                                   {ServoID::L_ANKLE_PITCH, -0.5293},
                                                                   {ServoID::R_ANKLE_ROLL, 0.2315},
                                                                   {ServoID::L_ANKLE_ROLL, -0.2315}}};
            for (const auto& [id, angle] : legs) {
                stand[nugus::index(id)] = angle;
            }

            // where those angles put the soles
            const kinematics::RobotModel model = kinematics::parse_urdf_file(nugus::robot_files().urdf);
            const kinematics::ServoMap map(model, nugus::SERVO_JOINTS);
            kinematics::KinematicsData data(model);
            Eigen::VectorXd q = model.neutral_configuration();
            map.to_model(Eigen::Map<const Eigen::VectorXd>(stand.data(), static_cast<Eigen::Index>(stand.size())), q);
            kinematics::forward_kinematics(model, data, q);
            message::motion::LegIK task;
            task.Htl  = kinematics::relative_pose(data, model.link_index("torso"), model.link_index("left_foot_base"));
            task.Htr  = kinematics::relative_pose(data, model.link_index("torso"), model.link_index("right_foot_base"));
            task.gain = 0.7;

            std::vector<message::platform::ServoTarget> sent;
            PowerPlant plant(PowerPlant::stepped());
            plant.install<director::Director>();
            plant.install<LegIK>();
            plant.install<Servos>();
            plant.install<Parent>(task);
            plant.install<Recorder>(sent);
            plant.start();
            plant.advance_to(Clock::time_point(100ms));

            ASSERT_EQ(sent.size(), legs.size());
            for (const auto& t : sent) {
                const auto id = static_cast<ServoID>(t.id);
                EXPECT_GE(nugus::index(id), nugus::index(ServoID::R_HIP_YAW)) << "not a leg servo: " << t.id;
                EXPECT_LE(nugus::index(id), nugus::index(ServoID::L_ANKLE_ROLL)) << "not a leg servo: " << t.id;
                EXPECT_NEAR(t.position, stand[static_cast<std::size_t>(t.id)], 1e-3) << nugus::SERVO_TABLE[t.id].name;
                EXPECT_DOUBLE_EQ(t.gain, 0.7);
                EXPECT_TRUE(t.torque_enabled);
            }
        }

    }  // namespace
}  // namespace kestrel::module::actuation
