// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/RobotModel.hpp"

#include <gtest/gtest.h>

#include "TestSupport.hpp"

// g++ 12 reports a false -Wrestrict in inlined std::string code here (GCC bug 105329)
#pragma GCC diagnostic ignored "-Wrestrict"

namespace kestrel::kinematics {
    namespace {

        TEST(RobotModel, IndicesAndLookups) {
            const RobotModel m = test::nugus();
            EXPECT_EQ(m.link(0).name, "torso");
            EXPECT_EQ(m.link(0).parent, -1);
            for (int i = 1; i < m.n_links(); ++i) {
                EXPECT_LT(m.link(i).parent, i);  // parents first
            }
            EXPECT_EQ(m.joint_names().size(), 20U);
            EXPECT_EQ(m.joint_names().front(), "left_hip_yaw");
            EXPECT_EQ(m.find_link("nose"), std::nullopt);
            EXPECT_THROW(m.link_index("nose"), ModelError);
            EXPECT_THROW(m.q_index("left_foot_base"), ModelError);  // fixed joint
            EXPECT_EQ(m.find_joint_link("left_knee_pitch"), m.joint_link("left_knee_pitch"));
            EXPECT_EQ(m.link(m.joint_link("left_knee_pitch")).joint_name, "left_knee_pitch");
            EXPECT_EQ(m.find_joint_link("nose_joint"), std::nullopt);
            EXPECT_THROW(m.joint_link("nose_joint"), ModelError);
            EXPECT_TRUE(m.is_ancestor(0, m.link_index("left_foot_base")));
            EXPECT_FALSE(m.is_ancestor(m.link_index("left_hip_yaw"), m.link_index("right_foot_base")));
            // dof chain of the left ankle roll goes back to the left hip yaw
            int depth = 0;
            for (int j = m.q_index("left_ankle_roll"); j >= 0; j = m.dof_parent()[static_cast<std::size_t>(j)]) {
                ++depth;
            }
            EXPECT_EQ(depth, 6);
            const Eigen::VectorXd lo = m.lower_limits(), hi = m.upper_limits();
            EXPECT_DOUBLE_EQ(lo[m.q_index("left_knee_pitch")], 0.0);
            EXPECT_DOUBLE_EQ(hi[m.q_index("left_knee_pitch")], 2.7);
        }

        TEST(RobotModel, RejectsLinksOutOfOrder) {
            std::vector<Link> links(2);
            links[0].name   = "a";
            links[1].name   = "b";
            links[1].parent = 1;  // itself: not before it
            EXPECT_THROW(RobotModel("r", links, "test"), ModelError);
            EXPECT_THROW(RobotModel("r", {}, "test"), ModelError);
        }

    }  // namespace
}  // namespace kestrel::kinematics
