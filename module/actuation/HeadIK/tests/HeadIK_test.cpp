// SPDX-License-Identifier: MIT
// HeadIK through the Director on a one-thread stepped plant: the yaw and pitch the platform receives put the
// camera's optical axis (forward kinematics of the NUgus URDF) along the asked direction; a direction behind the
// robot is clamped to the head's joint limits.
#include "HeadIK.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "Servos.hpp"
#include "kestrel/director/Director.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/RobotModel.hpp"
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
            Parent(Environment env, Eigen::Vector3d uPCt) : BehaviourReactor(std::move(env)) {
                on<Startup>().then([this] { emit<Task>(std::make_unique<Root>(), 1); });
                on<Provide<Root>, Needs<message::motion::HeadIK>>().then([this, uPCt](const Root&) {
                    emit<Task>(std::make_unique<message::motion::HeadIK>(message::motion::HeadIK{uPCt, 0.8}));
                });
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

        /// yaw, pitch sent for a direction.
        std::vector<message::platform::ServoTarget> look(const Eigen::Vector3d& uPCt) {
            std::vector<message::platform::ServoTarget> sent;
            PowerPlant plant(PowerPlant::stepped());
            plant.install<director::Director>();
            plant.install<HeadIK>();
            plant.install<Servos>();
            plant.install<Parent>(uPCt);
            plant.install<Recorder>(sent);
            plant.start();
            plant.advance_to(Clock::time_point(100ms));
            return sent;
        }

        TEST(HeadIK, TheCameraAxisEndsAlongTheDirection) {
            const Eigen::Vector3d uPCt = Eigen::Vector3d(1.0, 0.4, -0.5).normalized();
            const auto sent            = look(uPCt);
            ASSERT_EQ(sent.size(), 2U);
            EXPECT_EQ(sent[0].id, static_cast<int>(nugus::ServoID::HEAD_YAW));
            EXPECT_EQ(sent[1].id, static_cast<int>(nugus::ServoID::HEAD_PITCH));
            EXPECT_DOUBLE_EQ(sent[0].gain, 0.8);

            // forward kinematics of the sent angles: the camera's x axis in the torso frame
            const kinematics::RobotModel model = kinematics::parse_urdf_file(nugus::robot_files().urdf);
            kinematics::KinematicsData data(model);
            Eigen::VectorXd q              = model.neutral_configuration();
            q[model.q_index("neck_yaw")]   = sent[0].position;
            q[model.q_index("head_pitch")] = sent[1].position;
            kinematics::forward_kinematics(model, data, q);
            const Eigen::Vector3d axis =
                kinematics::relative_pose(data, model.link_index("torso"), model.link_index("left_camera"))
                    .linear()
                    .col(0);
            EXPECT_LT(std::acos(std::clamp(axis.dot(uPCt), -1.0, 1.0)), 1e-6);
        }

        TEST(HeadIK, ADirectionBehindIsClampedToTheJointLimits) {
            const auto sent = look(Eigen::Vector3d(-1.0, 0.05, 0.0));
            ASSERT_EQ(sent.size(), 2U);
            const auto& yaw   = nugus::SERVO_TABLE[nugus::index(nugus::ServoID::HEAD_YAW)];
            const auto& pitch = nugus::SERVO_TABLE[nugus::index(nugus::ServoID::HEAD_PITCH)];
            EXPECT_GE(sent[0].position, yaw.lower - 1e-9);
            EXPECT_LE(sent[0].position, yaw.upper + 1e-9);
            EXPECT_GE(sent[1].position, pitch.lower - 1e-9);
            EXPECT_LE(sent[1].position, pitch.upper + 1e-9);
            EXPECT_GT(std::abs(sent[0].position), 1.0);  // turned as far as it goes towards the back
        }

    }  // namespace
}  // namespace kestrel::module::actuation
