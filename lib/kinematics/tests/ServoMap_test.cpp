// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/ServoMap.hpp"

#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::kinematics {
    namespace {

        TEST(ServoMap, ServoIdOrderToModelOrderAndBack) {
            const RobotModel m = test::nugus();
            const ServoMap map(m, nugus::SERVO_JOINTS);
            ASSERT_EQ(map.size(), nugus::SERVO_COUNT);
            // the model's q order (depth-first: legs, head, arms) differs from ServoID order
            EXPECT_EQ(map.q_index(nugus::index(nugus::ServoID::R_SHOULDER_PITCH)), m.q_index("right_shoulder_pitch"));
            EXPECT_EQ(map.q_index(nugus::index(nugus::ServoID::L_HIP_YAW)), 0);
            EXPECT_EQ(map.servo_index(0), static_cast<int>(nugus::index(nugus::ServoID::L_HIP_YAW)));
            Eigen::VectorXd servo(20);
            for (int i = 0; i < 20; ++i) {
                servo[i] = 0.01 * i;
            }
            Eigen::VectorXd q = Eigen::VectorXd::Constant(m.n_q(), -9.0);
            map.to_model(servo, q);
            EXPECT_DOUBLE_EQ(q[m.q_index("head_pitch")], 0.19);
            EXPECT_DOUBLE_EQ(q[m.q_index("right_knee_pitch")], 0.12);
            Eigen::VectorXd back(20);
            map.to_servo(q, back);
            EXPECT_EQ(back, servo);
        }

        TEST(ServoMap, BadNames) {
            const RobotModel m                          = test::nugus();
            const std::vector<std::string_view> unknown = {"left_knee"};
            EXPECT_THROW(ServoMap(m, unknown), ModelError);
            const std::vector<std::string_view> twice = {"neck_yaw", "neck_yaw"};
            EXPECT_THROW(ServoMap(m, twice), ModelError);
            const std::vector<std::string_view> fixed = {"imu"};
            EXPECT_THROW(ServoMap(m, fixed), ModelError);
        }

    }  // namespace
}  // namespace kestrel::kinematics
