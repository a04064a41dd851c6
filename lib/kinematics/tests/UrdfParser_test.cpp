// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/UrdfParser.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TestSupport.hpp"

namespace kestrel::kinematics {
    namespace {

        using ::testing::HasSubstr;

        /// the error message of parsing `urdf`, or "" when it parses
        std::string error_of(const std::string& urdf) {
            try {
                parse_urdf_string(urdf, "test.urdf");
            } catch (const ModelError& e) {
                return e.what();
            }
            return "";
        }

        const char* const TWO_LINKS = R"(<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="2" effort="3" velocity="4"/>
  </joint>
</robot>)";

        TEST(UrdfParser, ReadsJointsOriginsInertialsAndLimits) {
            const RobotModel m = parse_urdf_string(TWO_LINKS);
            EXPECT_EQ(m.name(), "r");
            ASSERT_EQ(m.n_links(), 2);
            EXPECT_EQ(m.n_q(), 1);
            const Link& arm = m.link(m.link_index("arm"));
            EXPECT_EQ(arm.joint_name, "shoulder");
            EXPECT_EQ(arm.joint_type, JointType::REVOLUTE);
            EXPECT_EQ(arm.parent, 0);
            EXPECT_TRUE(arm.rJPp.isApprox(Eigen::Vector3d(0, 0, 0.5)));
            EXPECT_TRUE((arm.Rpj * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
            EXPECT_EQ(arm.axis, Eigen::Vector3d::UnitY());
            EXPECT_EQ(arm.axis_code, 1);
            EXPECT_DOUBLE_EQ(arm.mass, 1.5);
            EXPECT_TRUE(arm.rCLl.isApprox(Eigen::Vector3d(0.1, 0, 0)));
            EXPECT_DOUBLE_EQ(arm.inertia(1, 1), 0.02);
            EXPECT_DOUBLE_EQ(arm.limits.lower, -1.0);
            EXPECT_DOUBLE_EQ(arm.limits.upper, 2.0);
            EXPECT_DOUBLE_EQ(arm.limits.effort, 3.0);
            EXPECT_DOUBLE_EQ(arm.limits.velocity, 4.0);
            EXPECT_DOUBLE_EQ(m.total_mass(), 1.5);
        }

        TEST(UrdfParser, AllJointTypes) {
            const RobotModel m = parse_urdf_string(R"(<robot name="t">
  <link name="world"/> <link name="body"/> <link name="slider"/> <link name="wheel"/> <link name="tool"/>
  <joint name="free" type="floating"><parent link="world"/><child link="body"/></joint>
  <joint name="slide" type="prismatic"><parent link="body"/><child link="slider"/><axis xyz="0 0 2"/>
    <limit lower="0" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="spin" type="continuous"><parent link="slider"/><child link="wheel"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="weld" type="fixed"><parent link="wheel"/><child link="tool"/><origin xyz="1 0 0"/></joint>
</robot>)");
            EXPECT_EQ(m.n_q(), 7 + 1 + 1);
            EXPECT_EQ(m.n_v(), 6 + 1 + 1);
            const Link& slider = m.link(m.link_index("slider"));
            EXPECT_EQ(slider.joint_type, JointType::PRISMATIC);
            EXPECT_EQ(slider.axis, Eigen::Vector3d::UnitZ());  // normalised
            EXPECT_EQ(slider.q_index, 7);
            EXPECT_EQ(slider.v_index, 6);
            const Link& wheel = m.link(m.link_index("wheel"));
            EXPECT_EQ(wheel.joint_type, JointType::CONTINUOUS);
            EXPECT_EQ(wheel.axis, Eigen::Vector3d::UnitX());  // URDF default axis
            EXPECT_TRUE(std::isinf(wheel.limits.lower));      // continuous joints have no position limits
            EXPECT_EQ(m.link(m.link_index("tool")).joint_type, JointType::FIXED);
            const Eigen::VectorXd q0 = m.neutral_configuration();
            EXPECT_EQ(q0[3], 1.0);  // identity quaternion w
            EXPECT_EQ(m.joint_names(), (std::vector<std::string>{"free", "slide", "spin"}));
        }

        TEST(UrdfParser, DepthFirstOrderFollowsTheTree) {
            // joints listed out of tree order still give parents before children
            const RobotModel m = parse_urdf_string(R"(<robot name="o">
  <link name="c"/> <link name="b"/> <link name="a"/>
  <joint name="bc" type="revolute"><parent link="b"/><child link="c"/><limit lower="-1" upper="1"/></joint>
  <joint name="ab" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1"/></joint>
</robot>)");
            EXPECT_EQ(m.link(0).name, "a");
            EXPECT_EQ(m.link(1).name, "b");
            EXPECT_EQ(m.link(2).name, "c");
            EXPECT_EQ(m.q_index("ab"), 0);
            EXPECT_EQ(m.q_index("bc"), 1);
        }

        TEST(UrdfParser, LimitWithoutBoundsIsUnlimited) {
            const RobotModel m = parse_urdf_string(R"(<robot name="u"><link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit effort="1" velocity="20"/></joint></robot>)");
            EXPECT_TRUE(std::isinf(m.link(1).limits.lower));
            EXPECT_TRUE(std::isinf(m.link(1).limits.upper));
        }

        TEST(UrdfParser, InertiaIsRotatedIntoLinkAxes) {
            // the inertial frame's y is the link's x after a quarter turn about z
            const RobotModel m = parse_urdf_string(R"(<robot name="r"><link name="a"><inertial>
  <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/><mass value="2"/>
  <inertia ixx="1" iyy="2" izz="3" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>)");
            const Link& a      = m.link(0);
            EXPECT_DOUBLE_EQ(a.mass, 2.0);
            EXPECT_NEAR(a.inertia(0, 0), 2.0, 1e-12);
            EXPECT_NEAR(a.inertia(1, 1), 1.0, 1e-12);
            EXPECT_NEAR(a.inertia(2, 2), 3.0, 1e-12);
            EXPECT_NEAR(a.rCLl.x(), 0.1, 1e-12);
        }

        TEST(UrdfParser, ReadsCollisionBoxesAndSkipsOtherShapes) {
            const RobotModel m = parse_urdf_string(R"(<robot name="r"><link name="a">
  <collision><origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/><geometry><box size="0.4 0.5 0.6"/></geometry></collision>
  <collision><geometry><cylinder radius="0.1" length="0.2"/></geometry></collision>
  <collision><geometry><sphere radius="0.1"/></geometry></collision>
  <collision><geometry><mesh filename="package://r/a.stl"/></geometry></collision>
  <collision><geometry><box size="0 0 0"/></geometry></collision>
  <visual><geometry><box size="9 9 9"/></geometry></visual>
</link></robot>)");
            const Link& a      = m.link(0);
            ASSERT_EQ(a.collision_boxes.size(), 2U);  // the two boxes in file order; visuals are not collisions
            const CollisionBox& b = a.collision_boxes[0];
            EXPECT_EQ(b.rBLl, Eigen::Vector3d(0.1, 0.2, 0.3));
            EXPECT_EQ(b.size, Eigen::Vector3d(0.4, 0.5, 0.6));
            EXPECT_TRUE((b.Rlb * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
            EXPECT_EQ(a.collision_boxes[1].size, Eigen::Vector3d::Zero());  // placeholder boxes are kept
            EXPECT_TRUE(a.collision_boxes[1].Rlb.isIdentity(0.0));          // no <origin>: the link frame
        }

        TEST(UrdfParser, ErrorsNameTheElement) {
            // each malformed input gives an error naming the file, the element and what was expected
            const std::string head = R"(<robot name="bad"><link name="a"/><link name="b"/>)";
            EXPECT_THAT(
                error_of(head + R"(<joint name="j" type="fixed"><parent link="x"/><child link="b"/></joint></robot>)"),
                AllOf(HasSubstr("test.urdf:1"), HasSubstr("joint 'j'"), HasSubstr("parent link 'x' does not exist")));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a"/><link name="b"/><link name="c"/>
<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
<joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
<joint name="ca" type="fixed"><parent link="c"/><child link="a"/></joint></robot>)"),
                        HasSubstr("cycle"));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="r"/><link name="a"/><link name="b"/>
<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
<joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)"),
                        AllOf(HasSubstr("link 'a'"), HasSubstr("cycle")));
            EXPECT_THAT(error_of(head + "</robot>"), AllOf(HasSubstr("two root links"), HasSubstr("'a' and 'b'")));
            EXPECT_THAT(
                error_of(head + R"(<joint name="j" type="planar"><parent link="a"/><child link="b"/></joint></robot>)"),
                AllOf(HasSubstr("joint 'j'"), HasSubstr("unknown joint type 'planar'")));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a"/><link name="b">
  <inertial><mass value="1"/><inertia ixx="-0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)"),
                        AllOf(HasSubstr("test.urdf:2"),
                              HasSubstr("link 'b' <inertial> <inertia>"),
                              HasSubstr("positive semi-definite")));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a"/><link name="b">
  <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5"/></inertial></link>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)"),
                        HasSubstr("I1 + I2 >= I3"));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a"/><link name="b">
  <inertial><mass value="-1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)"),
                        AllOf(HasSubstr("<mass>"), HasSubstr("mass >= 0")));
            EXPECT_THAT(error_of(head + R"(<joint name="j" type="fixed"><parent link="a"/><child link="b"/>
<origin xyz="0 1.0x 0"/></joint></robot>)"),
                        AllOf(HasSubstr("test.urdf:2"),
                              HasSubstr("joint 'j' <origin> attribute 'xyz'"),
                              HasSubstr("expected a number, got '1.0x'")));
            EXPECT_THAT(error_of(head + R"(<joint name="j" type="revolute"><parent link="a"/><child link="b"/>
<limit lower="abc" upper="1"/></joint></robot>)"),
                        AllOf(HasSubstr("joint 'j' <limit> attribute 'lower'"), HasSubstr("'abc'")));
            EXPECT_THAT(error_of(head + R"(<joint name="j" type="fixed"><parent link="a"/><child link="b"/>
<origin xyz="0 1"/></joint></robot>)"),
                        HasSubstr("expected 3 numbers"));
            EXPECT_THAT(error_of(head + R"(<joint name="j" type="fixed"><parent link="a"/></joint></robot>)"),
                        HasSubstr("missing <child link=...>"));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a"/><link name="a"/></robot>)"),
                        HasSubstr("link 'a' is defined twice"));
            EXPECT_THAT(error_of("<robot name='bad'><link name='a'></robot>"), HasSubstr("not well-formed XML"));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a">
  <collision><geometry><box size="0.1 -0.2 0.3"/></geometry></collision></link></robot>)"),
                        AllOf(HasSubstr("test.urdf:2"),
                              HasSubstr("link 'a' <collision> <box>"),
                              HasSubstr("expected edge lengths >= 0 m, got size '0.1 -0.2 0.3'")));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a">
  <collision><geometry><box/></geometry></collision></link></robot>)"),
                        AllOf(HasSubstr("test.urdf:2"), HasSubstr("<box>: missing attribute 'size'")));
            EXPECT_THAT(
                error_of(R"(<robot name="bad"><link name="a">
  <collision><geometry><box size="0.1 0.2"/></geometry></collision></link></robot>)"),
                AllOf(HasSubstr("link 'a' <collision> <box> attribute 'size'"), HasSubstr("expected 3 numbers")));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a">
  <collision><origin xyz="0 0 z"/><geometry><box size="1 1 1"/></geometry></collision></link></robot>)"),
                        HasSubstr("link 'a' <collision> <origin> attribute 'xyz'"));
            EXPECT_THAT(
                error_of(R"(<robot name="bad"><link name="a">
  <collision><geometry/></collision></link></robot>)"),
                AllOf(HasSubstr("test.urdf:2"), HasSubstr("link 'a' <collision>: missing <geometry> with a shape")));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="c"/></joint></robot>)"),
                        AllOf(HasSubstr("test.urdf:2"), HasSubstr("joint 'j': child link 'c' does not exist")));
            EXPECT_THAT(error_of("<model/>"), HasSubstr("expected a <robot> root element"));
            EXPECT_THAT(error_of(R"(<robot name="bad"><link name="a"/><link name="b"/><link name="c"/>
<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
<joint name="cb" type="fixed"><parent link="c"/><child link="b"/></joint></robot>)"),
                        AllOf(HasSubstr("joint 'cb'"), HasSubstr("already has parent joint 'ab'")));
        }

        TEST(UrdfParser, MissingFileNamesThePath) {
            try {
                parse_urdf_file("/nonexistent/robot.urdf");
                FAIL() << "expected a ModelError";
            } catch (const ModelError& e) {
                EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.urdf: no such file"));
            }
        }

        std::string urdf_error(const std::function<void()>& f) {
            try {
                f();
            } catch (const ModelError& e) {
                return e.what();
            }
            return "no error";
        }

        TEST(UrdfParser, AFileThatIsNotARegularFileIsNamed) {
            const auto dir = std::filesystem::temp_directory_path() / "kestrel_urdf_dir.urdf";
            std::filesystem::create_directories(dir);
            EXPECT_EQ(urdf_error([&] { (void)parse_urdf_file(dir); }),
                      dir.string() + ": is a directory, expected a URDF file");
            std::filesystem::remove_all(dir);
            EXPECT_EQ(urdf_error([&] { (void)parse_urdf_file(dir); }),
                      dir.string() + ": no such file, expected a URDF file");
            EXPECT_EQ(urdf_error([] { (void)parse_urdf_file("/dev/null"); }),
                      "/dev/null: is not a regular file, expected a URDF file");
        }

        TEST(UrdfParser, TheLinkCountIsBounded) {
            std::string text = "<robot name=\"many\">";
            for (std::size_t i = 0; i <= MAX_URDF_LINKS; ++i) {
                text += "<link name=\"l" + std::to_string(i) + "\"/>";
            }
            text += "</robot>";
            EXPECT_NE(urdf_error([&] { (void)parse_urdf_string(text, "many.urdf"); }).find("more than 512 links"),
                      std::string::npos);
        }

        TEST(UrdfParser, ProjectNugus) {
            const RobotModel m = test::nugus();
            EXPECT_EQ(m.name(), "nugus");
            EXPECT_EQ(m.n_links(), 26);
            EXPECT_EQ(m.n_q(), 20);
            EXPECT_NEAR(m.total_mass(), 6.681, 5e-4);
            for (const Link& l : m.links()) {
                if (l.joint_type == JointType::REVOLUTE) {
                    EXPECT_TRUE(std::isfinite(l.limits.lower) && std::isfinite(l.limits.upper)) << l.joint_name;
                    EXPECT_EQ(l.axis_code, 2) << l.joint_name;
                }
            }
        }

        TEST(UrdfParser, ProjectNugusFrames) {
            // facts the simulator's world builder relies on (robot/nugus/README.md, motion.md §1)
            const RobotModel m = test::nugus();
            int revolute = 0, fixed = 0;
            for (const Link& l : m.links()) {
                revolute += l.joint_type == JointType::REVOLUTE ? 1 : 0;
                fixed += l.parent >= 0 && l.joint_type == JointType::FIXED ? 1 : 0;
            }
            EXPECT_EQ(revolute, 20);
            EXPECT_EQ(fixed, 5);  // two soles, two cameras, the imu frame
            EXPECT_NEAR(m.link(m.joint_link("left_hip_yaw")).rJPp.y(), 0.055, 1e-12);
            const Link& sole = m.link(m.link_index("left_foot_base"));
            EXPECT_EQ(sole.joint_type, JointType::FIXED);
            EXPECT_EQ(m.link(sole.parent).name, "left_foot");
            EXPECT_TRUE(m.find_link("imu").has_value());
            // one box per foot, 0.057 x 0.132 x 0.216 m, whose face on the sole side lies in the sole plane z = 0
            for (const char* side : {"left", "right"}) {
                const Link& foot = m.link(m.link_index(std::string(side) + "_foot"));
                ASSERT_EQ(foot.collision_boxes.size(), 1U) << side;
                const CollisionBox& box = foot.collision_boxes[0];
                EXPECT_NEAR(box.size.x(), 0.057, 1e-3);
                EXPECT_NEAR(box.size.y(), 0.132, 1e-3);
                EXPECT_NEAR(box.size.z(), 0.216, 1e-3);
                const Link& foot_sole = m.link(m.link_index(std::string(side) + "_foot_base"));
                double lowest         = std::numeric_limits<double>::infinity();
                for (int c = 0; c < 8; ++c) {
                    const Eigen::Vector3d sign((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
                    const Eigen::Vector3d rCLl = box.rBLl + box.Rlb * (0.5 * box.size.cwiseProduct(sign));
                    lowest = std::min(lowest, (foot_sole.Rpj.transpose() * (rCLl - foot_sole.rJPp)).z());
                }
                EXPECT_NEAR(lowest, 0.0, 1e-5) << side;
            }
            // every revolute joint of robot/nugus has both limits (lib/sim used to read them separately)
            EXPECT_TRUE(std::isfinite(m.link(m.joint_link("right_ankle_pitch")).limits.lower));
        }

        TEST(UrdfParser, ReferenceUrdfs) {
            if (!test::shared_available()) {
                GTEST_SKIP() << "../shared/reference/nugus is absent: reference URDF check skipped";
            }
            const std::filesystem::path dir = std::filesystem::path(KESTREL_SHARED_DIR) / "reference" / "nugus";
            const RobotModel nugus          = parse_urdf_file(dir / "nugus.urdf");
            EXPECT_EQ(nugus.name(), "onshape");
            EXPECT_EQ(nugus.n_links(), 25);
            EXPECT_EQ(nugus.n_q(), 20);
            EXPECT_NEAR(nugus.total_mass(), 6.681, 5e-4);
            std::size_t boxes = 0;
            for (const Link& l : nugus.links()) {
                boxes += l.collision_boxes.size();
            }
            EXPECT_EQ(boxes, 25U);  // every collision of the export is a box
            // the export leaves right_ankle_pitch without bounds
            EXPECT_TRUE(std::isinf(nugus.link(nugus.joint_link("right_ankle_pitch")).limits.lower));
            const RobotModel kuka = parse_urdf_file(dir / "kuka.urdf");
            EXPECT_EQ(kuka.name(), "kuka_lwr");
            EXPECT_EQ(kuka.n_q(), 7);
            EXPECT_EQ(kuka.link(kuka.joint_link("kuka_arm_1_joint")).axis_code, 4);  // -y
            for (const Link& l : kuka.links()) {
                EXPECT_TRUE(l.collision_boxes.empty()) << l.name;  // its collisions are meshes, which are skipped
            }
        }

    }  // namespace
}  // namespace kestrel::kinematics
