// SPDX-License-Identifier: MIT
#include "kestrel/sim/Urdf.hpp"

#include <gtest/gtest.h>

#include "TestRobot.hpp"
#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {
    namespace {

        std::string rejection(const std::string& xml) {
            try {
                parse_urdf(xml, "test.urdf");
            } catch (const Error& e) {
                return e.what();
            }
            return "";
        }

        TEST(Urdf, ReadsTheNugus) {
            KESTREL_NUGUS_OR_SKIP(file);
            const Urdf urdf = load_urdf(file);
            EXPECT_EQ(urdf.root, "torso");
            int revolute = 0, fixed = 0;
            for (const auto& j : urdf.joints) {
                revolute += j.type == UrdfJointType::REVOLUTE ? 1 : 0;
                fixed += j.type == UrdfJointType::FIXED ? 1 : 0;
            }
            EXPECT_EQ(revolute, 20);
            EXPECT_GE(fixed, 4);  // two soles, two cameras (and robot/nugus's imu frame)
            EXPECT_EQ(urdf.links.size(), static_cast<std::size_t>(fixed + revolute + 1));
            double mass = 0.0;
            for (const auto& l : urdf.links) {
                mass += l.mass;
            }
            EXPECT_NEAR(mass, 6.681, 0.001);  // motion.md §1.5
            // hip yaw sits 0.055 m left of the torso origin; the right ankle pitch has no limits in this URDF
            EXPECT_NEAR(urdf.joint("left_hip_yaw")->Hpc.translation().y(), 0.055, 1e-12);
            EXPECT_TRUE(urdf.joint("left_ankle_pitch")->limited);
            EXPECT_EQ(urdf.parent_joint("left_foot_base")->parent, "left_foot");
            EXPECT_EQ(urdf.link("left_foot")->boxes.size(), 1U);
        }

        TEST(Urdf, RpyIsFixedAxisRollPitchYaw) {
            const Urdf u  = parse_urdf(R"(<robot name="r"><link name="a"/><link name="b"/>
                <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
                <origin xyz="1 2 3" rpy="0 0 1.5707963267948966"/><axis xyz="0 0 2"/>
                <limit lower="-1" upper="1"/></joint></robot>)",
                                      "inline");
            const auto& j = *u.joint("j");
            EXPECT_TRUE((j.Hpc.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
            EXPECT_TRUE(j.axis.isApprox(Eigen::Vector3d::UnitZ()));  // normalised
            EXPECT_EQ(j.lower, -1.0);
        }

        TEST(Urdf, InertiaIsRotatedIntoLinkAxes) {
            const Urdf u  = parse_urdf(R"(<robot name="r"><link name="a"><inertial>
                <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/><mass value="2"/>
                <inertia ixx="1" iyy="2" izz="3" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>)",
                                      "inline");
            const auto& l = *u.link("a");
            EXPECT_EQ(l.mass, 2.0);
            EXPECT_NEAR(l.inertia(0, 0), 2.0, 1e-12);  // the inertial frame's y is the link's x
            EXPECT_NEAR(l.inertia(1, 1), 1.0, 1e-12);
            EXPECT_NEAR(l.rCLl.x(), 0.1, 1e-12);
        }

        TEST(Urdf, MissingFileNamesThePath) {
            try {
                load_urdf("/nonexistent/robot.urdf");
                FAIL() << "expected an error";
            } catch (const Error& e) {
                EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: cannot read robot file (does it exist?)");
            }
        }

        TEST(Urdf, BadInputNamesTheElement) {
            EXPECT_NE(rejection("<robot><link name='a'>").find("test.urdf: line"), std::string::npos);
            EXPECT_EQ(rejection("<mujoco/>"), "test.urdf: document: no <robot> element (is this a URDF file?)");
            EXPECT_EQ(rejection("<robot><link name='a'/><joint name='j' type='fixed'><parent link='a'/>"
                                "<child link='b'/></joint></robot>"),
                      "test.urdf: <joint name=\"j\">: child link 'b' is not defined");
            EXPECT_EQ(rejection("<robot><link name='a'/><link name='b'/></robot>"),
                      "test.urdf: <robot>: expected one root link, found 2");
            EXPECT_EQ(rejection("<robot><link name='a'/><link name='b'/><joint name='j' type='prismatic'>"
                                "<parent link='a'/><child link='b'/></joint></robot>"),
                      "test.urdf: <joint name=\"j\">: unsupported joint type 'prismatic' (expected revolute, "
                      "continuous or fixed)");
            EXPECT_EQ(rejection("<robot><link name='a'><inertial><mass value='-1'/></inertial></link></robot>"),
                      "test.urdf: <link name=\"a\">: negative mass -1.000000 kg");
            EXPECT_EQ(rejection("<robot><link name='a'/><link name='a'/></robot>"),
                      "test.urdf: <link name=\"a\">: defined twice");
        }

    }  // namespace
}  // namespace kestrel::sim
