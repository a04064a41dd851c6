// SPDX-License-Identifier: MIT
#include "kestrel/nugus/ServoTable.hpp"

#include <algorithm>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include "kestrel/nugus/RobotFiles.hpp"

namespace kestrel::nugus {
    namespace {

        TEST(ServoTable, RowsAreInServoIdOrder) {
            for (std::size_t i = 0; i < SERVO_COUNT; ++i) {
                EXPECT_EQ(index(SERVO_TABLE[i].id), i);
                EXPECT_EQ(SERVO_TABLE[i].bus_id, static_cast<int>(i) + 1);
                EXPECT_LT(SERVO_TABLE[i].lower, SERVO_TABLE[i].upper) << SERVO_TABLE[i].name;
            }
        }

        TEST(ServoTable, OneListOfNamesAndOneOfJoints) {
            for (std::size_t i = 0; i < SERVO_COUNT; ++i) {
                EXPECT_EQ(SERVO_NAMES[i], SERVO_TABLE[i].name);
                EXPECT_EQ(SERVO_JOINTS[i], SERVO_TABLE[i].joint);
            }
            static_assert(SERVO_NAMES[index(ServoID::R_HIP_PITCH)] == "R_HIP_PITCH");
            static_assert(SERVO_JOINTS[index(ServoID::HEAD_YAW)] == "neck_yaw");
        }

        TEST(ServoTable, LookupByNameAndJoint) {
            EXPECT_EQ(servo_id_from_name("L_KNEE"), ServoID::L_KNEE);
            EXPECT_EQ(servo_id_from_joint("neck_yaw"), ServoID::HEAD_YAW);
            EXPECT_EQ(servo_id_from_joint("right_elbow_pitch"), ServoID::R_ELBOW);
            EXPECT_FALSE(servo_id_from_name("LEFT_KNEE").has_value());
            EXPECT_FALSE(servo_id_from_joint("left_foot_base").has_value());
        }

        TEST(ServoTable, MirrorIsAnInvolutionAndLimitsAreMirrored) {
            for (const auto& row : SERVO_TABLE) {
                const auto& other = servo_info(row.mirror);
                EXPECT_EQ(other.mirror, row.id) << row.name;
                EXPECT_EQ(other.mirror_sign, row.mirror_sign) << row.name;
                EXPECT_EQ(other.model, row.model) << row.name;
                const double s = row.mirror_sign;
                EXPECT_DOUBLE_EQ(other.lower, std::min(s * row.lower, s * row.upper)) << row.name;
                EXPECT_DOUBLE_EQ(other.upper, std::max(s * row.lower, s * row.upper)) << row.name;
            }
            std::array<double, SERVO_COUNT> q{};
            for (std::size_t i = 0; i < SERVO_COUNT; ++i) {
                q[i] = 0.1 * static_cast<double>(i) - 0.7;
            }
            const auto m = mirror_positions(q);
            EXPECT_DOUBLE_EQ(m[index(ServoID::L_HIP_ROLL)], -q[index(ServoID::R_HIP_ROLL)]);
            EXPECT_DOUBLE_EQ(m[index(ServoID::L_KNEE)], q[index(ServoID::R_KNEE)]);
            EXPECT_DOUBLE_EQ(m[index(ServoID::HEAD_YAW)], -q[index(ServoID::HEAD_YAW)]);
            EXPECT_EQ(mirror_positions(m), q);
        }

        TEST(ServoTable, Encoder) {
            EXPECT_NEAR(ENCODER_RESOLUTION, 0.0015339807878856412, 1e-18);
            EXPECT_DOUBLE_EQ(angle_from_count(2048), 0.0);
            EXPECT_NEAR(angle_from_count(3072), std::numbers::pi / 2.0, 1e-15);
        }

        TEST(ServoTable, YamlFileMatchesTable) {
            const auto path       = robot_files().servo_table;
            const YAML::Node root = YAML::LoadFile(path.string());
            EXPECT_EQ(root["encoder"]["counts_per_revolution"].as<int>(), ENCODER_COUNTS_PER_REVOLUTION);
            EXPECT_EQ(root["encoder"]["zero_count"].as<int>(), ENCODER_ZERO_COUNT);
            EXPECT_NEAR(root["encoder"]["resolution"].as<double>(), ENCODER_RESOLUTION, 1e-18);
            for (const auto& m : SERVO_MODELS) {
                const YAML::Node node = root["models"][std::string(m.name)];
                ASSERT_TRUE(node) << m.name;
                EXPECT_DOUBLE_EQ(node["stall_torque"].as<double>(), m.stall_torque) << m.name;
                EXPECT_DOUBLE_EQ(node["max_velocity"].as<double>(), m.max_velocity) << m.name;
            }
            const YAML::Node servos = root["servos"];
            ASSERT_EQ(servos.size(), SERVO_COUNT);
            for (std::size_t i = 0; i < SERVO_COUNT; ++i) {
                const auto& row    = SERVO_TABLE[i];
                const YAML::Node s = servos[i];
                EXPECT_EQ(s["id"].as<std::size_t>(), i);
                EXPECT_EQ(s["name"].as<std::string>(), row.name);
                EXPECT_EQ(s["joint"].as<std::string>(), row.joint);
                EXPECT_EQ(s["model"].as<std::string>(), servo_model_info(row.model).name) << row.name;
                EXPECT_DOUBLE_EQ(s["lower"].as<double>(), row.lower) << row.name;
                EXPECT_DOUBLE_EQ(s["upper"].as<double>(), row.upper) << row.name;
                EXPECT_EQ(s["mirror"].as<std::string>(), servo_info(row.mirror).name) << row.name;
                EXPECT_EQ(s["mirror_sign"].as<int>(), row.mirror_sign) << row.name;
                EXPECT_EQ(s["bus_id"].as<int>(), row.bus_id) << row.name;
            }
        }

        TEST(ServoTable, UrdfJointsMatchTable) {
            tinyxml2::XMLDocument doc;
            ASSERT_EQ(doc.LoadFile(robot_files().urdf.c_str()), tinyxml2::XML_SUCCESS);
            std::map<std::string, const tinyxml2::XMLElement*> revolute;
            for (auto* j = doc.RootElement()->FirstChildElement("joint"); j != nullptr;
                 j       = j->NextSiblingElement("joint")) {
                if (std::string(j->Attribute("type")) == "revolute") {
                    revolute[j->Attribute("name")] = j;
                }
            }
            ASSERT_EQ(revolute.size(), SERVO_COUNT);
            for (const auto& row : SERVO_TABLE) {
                const auto it = revolute.find(std::string(row.joint));
                ASSERT_NE(it, revolute.end()) << row.joint;
                const auto* limit = it->second->FirstChildElement("limit");
                ASSERT_NE(limit, nullptr) << row.joint;
                EXPECT_DOUBLE_EQ(limit->DoubleAttribute("lower"), row.lower) << row.joint;
                EXPECT_DOUBLE_EQ(limit->DoubleAttribute("upper"), row.upper) << row.joint;
                const auto& model = servo_model_info(row.model);
                EXPECT_DOUBLE_EQ(limit->DoubleAttribute("effort"), model.stall_torque) << row.joint;
                EXPECT_DOUBLE_EQ(limit->DoubleAttribute("velocity"), model.max_velocity) << row.joint;
            }
        }

    }  // namespace
}  // namespace kestrel::nugus
