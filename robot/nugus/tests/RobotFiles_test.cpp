// SPDX-License-Identifier: MIT
#include "kestrel/nugus/RobotFiles.hpp"

#include <map>
#include <sstream>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include "kestrel/nugus/Camera.hpp"

namespace kestrel::nugus {
    namespace {

        using Pair = std::array<double, 2>;

        Eigen::Vector3d parse_vec(const char* text) {
            std::istringstream in(text);
            Eigen::Vector3d v;
            in >> v.x() >> v.y() >> v.z();
            return v;
        }

        Eigen::Isometry3d from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
            Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
            H.linear()          = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                             .toRotationMatrix();
            H.translation() = xyz;
            return H;
        }

        /// joint origins of the URDF keyed by child link (a tiny independent reader for these checks)
        struct UrdfJoint {
            std::string parent;
            Eigen::Isometry3d origin;
        };

        std::map<std::string, UrdfJoint> read_joints(const tinyxml2::XMLDocument& doc) {
            std::map<std::string, UrdfJoint> joints;
            for (const auto* j = doc.RootElement()->FirstChildElement("joint"); j != nullptr;
                 j             = j->NextSiblingElement("joint")) {
                const auto* o                                            = j->FirstChildElement("origin");
                joints[j->FirstChildElement("child")->Attribute("link")] = {
                    j->FirstChildElement("parent")->Attribute("link"),
                    from_xyz_rpy(parse_vec(o->Attribute("xyz")), parse_vec(o->Attribute("rpy")))};
            }
            return joints;
        }

        Eigen::Isometry3d zero_pose(const std::map<std::string, UrdfJoint>& joints, const std::string& link) {
            const auto it = joints.find(link);
            return it == joints.end() ? Eigen::Isometry3d::Identity()
                                      : zero_pose(joints, it->second.parent) * it->second.origin;
        }

        TEST(RobotFiles, FilesExist) {
            const auto files = robot_files();
            EXPECT_TRUE(std::filesystem::is_regular_file(files.manifest)) << files.manifest;
            EXPECT_TRUE(std::filesystem::is_regular_file(files.urdf)) << files.urdf;
            EXPECT_TRUE(std::filesystem::is_regular_file(files.scripts / "Stand.yaml")) << files.scripts;
            EXPECT_EQ(files.urdf.parent_path(), files.folder);
            EXPECT_TRUE(std::filesystem::is_regular_file(files.servo_table)) << files.servo_table;
            EXPECT_TRUE(std::filesystem::is_regular_file(files.camera)) << files.camera;
        }

        TEST(RobotFiles, CameraYamlMatchesHeaderAndUrdf) {
            const YAML::Node cam = YAML::LoadFile(robot_files().camera.string());
            EXPECT_EQ(cam["frame"].as<std::string>(), HEAD_CAMERA_FRAME);
            EXPECT_EQ(cam["parent"].as<std::string>(), HEAD_CAMERA_PARENT);
            const auto xyz = cam["pose_in_parent"]["xyz"].as<std::array<double, 3>>();
            const auto rpy = cam["pose_in_parent"]["rpy"].as<std::array<double, 3>>();
            for (int i = 0; i < 3; ++i) {
                EXPECT_DOUBLE_EQ(xyz[i], HEAD_CAMERA_XYZ[i]);
                EXPECT_NEAR(rpy[i], HEAD_CAMERA_RPY[i], 1e-15);
            }
            const auto check_lens = [](const YAML::Node& node, const CameraLens& lens) {
                EXPECT_EQ(node["projection"].as<std::string>(),
                          lens.projection == Projection::RECTILINEAR ? "rectilinear" : "equidistant");
                EXPECT_EQ(node["width"].as<int>(), lens.width);
                EXPECT_EQ(node["height"].as<int>(), lens.height);
                EXPECT_NEAR(node["horizontal_fov"].as<double>(), lens.horizontal_fov, 1e-15);
                EXPECT_DOUBLE_EQ(node["focal_length_px"].as<double>(), lens.focal_length_px);
                EXPECT_EQ(node["centre_offset_px"].as<Pair>(), lens.centre_offset_px);
            };
            check_lens(cam["lens"], HEAD_CAMERA_RECTILINEAR);
            check_lens(cam["fisheye"], HEAD_CAMERA_FISHEYE);
            EXPECT_EQ(cam["fisheye"]["k"].as<Pair>(), HEAD_CAMERA_FISHEYE.k);
            // the pinhole focal length follows from the field of view
            EXPECT_NEAR(HEAD_CAMERA_RECTILINEAR.focal_length_px,
                        0.5 * HEAD_CAMERA_RECTILINEAR.width / std::tan(0.5 * HEAD_CAMERA_RECTILINEAR.horizontal_fov),
                        1e-9);

            tinyxml2::XMLDocument doc;
            ASSERT_EQ(doc.LoadFile(robot_files().urdf.c_str()), tinyxml2::XML_SUCCESS);
            const auto joints     = read_joints(doc);
            const auto& cam_joint = joints.at(std::string(HEAD_CAMERA_FRAME));
            EXPECT_EQ(cam_joint.parent, HEAD_CAMERA_PARENT);
            const Eigen::Isometry3d Hhc = from_xyz_rpy({xyz[0], xyz[1], xyz[2]}, {rpy[0], rpy[1], rpy[2]});
            EXPECT_TRUE(cam_joint.origin.isApprox(Hhc, 1e-12));

            // at the zero configuration the camera sits where camera.yaml says, looking 2 deg down, y left
            const Eigen::Isometry3d Htc = zero_pose(joints, std::string(HEAD_CAMERA_FRAME));
            const auto expected         = cam["zero_pose_in_torso"]["xyz"].as<std::array<double, 3>>();
            EXPECT_NEAR(Htc.translation().x(), expected[0], 1e-6);
            EXPECT_NEAR(Htc.translation().y(), expected[1], 1e-6);
            EXPECT_NEAR(Htc.translation().z(), expected[2], 1e-6);
            const double pitch        = cam["zero_pose_in_torso"]["pitch"].as<double>();
            const Eigen::Matrix3d Rtc = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
            EXPECT_TRUE(Htc.linear().isApprox(Rtc, 1e-9)) << Htc.linear();
        }

        TEST(RobotFiles, SoleFramesAtZeroPose) {
            tinyxml2::XMLDocument doc;
            ASSERT_EQ(doc.LoadFile(robot_files().urdf.c_str()), tinyxml2::XML_SUCCESS);
            const auto joints = read_joints(doc);
            for (const auto& [name, y] : {std::pair{"left_foot_base", 0.055}, std::pair{"right_foot_base", -0.055}}) {
                const Eigen::Isometry3d Htf = zero_pose(joints, name);
                EXPECT_NEAR(Htf.translation().x(), -0.0348, 1e-4) << name;
                EXPECT_NEAR(Htf.translation().y(), y, 1e-9) << name;
                EXPECT_NEAR(Htf.translation().z(), -0.4987, 1e-4) << name;
                EXPECT_TRUE(Htf.linear().isIdentity(1e-12)) << name << "\n" << Htf.linear();
            }
            EXPECT_TRUE(zero_pose(joints, "imu").isApprox(Eigen::Isometry3d::Identity()));
        }

    }  // namespace
}  // namespace kestrel::nugus
