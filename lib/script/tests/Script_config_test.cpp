// SPDX-License-Identifier: MIT
#include "kestrel/script/Script_config.hpp"

#include <array>
#include <fstream>

#include <gtest/gtest.h>

#include "kestrel/config/Config.hpp"

namespace kestrel::script {
    namespace {

        constexpr std::array<std::string_view, 3> NAMES{"R_KNEE", "L_KNEE", "HEAD_YAW"};

        std::string error_of(std::string_view yaml) {
            try {
                (void)read_script(config::Document::from_string(yaml, "Bad.yaml"), NAMES, "Bad");
            } catch (const config::Error& e) {
                return e.what();
            }
            return "";
        }

        TEST(ScriptConfig, ReadsFramesAndTargets) {
            const auto doc = config::Document::from_string(R"(
frames:
  - duration: 0.5
    targets:
      - { servo: L_KNEE, position: 1.2, gain: 0.7, torque: 0.0 }
      - { servo: HEAD_YAW, position: -0.3, gain: 1.0 }
  - duration: 1.5
    targets: []
)",
                                                           "Test.yaml");
            const Script s = read_script(doc, NAMES, "Test");
            ASSERT_EQ(s.frames.size(), 2U);
            EXPECT_DOUBLE_EQ(s.frames[0].duration.count(), 0.5);
            ASSERT_EQ(s.frames[0].targets.size(), 2U);
            EXPECT_EQ(s.frames[0].targets[0].servo, 1U);
            EXPECT_DOUBLE_EQ(s.frames[0].targets[0].position, 1.2);
            EXPECT_DOUBLE_EQ(s.frames[0].targets[0].gain, 0.7);
            EXPECT_DOUBLE_EQ(s.frames[0].targets[0].torque, 0.0);
            EXPECT_EQ(s.frames[0].targets[1].servo, 2U);
            EXPECT_DOUBLE_EQ(s.frames[0].targets[1].gain, 1.0);
            EXPECT_DOUBLE_EQ(s.frames[0].targets[1].torque, 1.0);  // the one optional key: full torque
            EXPECT_DOUBLE_EQ(s.duration(), 2.0);
        }

        TEST(ScriptConfig, ErrorsNameTheFileAndKey) {
            const std::string unknown =
                error_of("frames:\n  - duration: 1\n    targets:\n      - {servo: R_KNE, position: 0, gain: 1}\n");
            EXPECT_NE(unknown.find("Bad.yaml"), std::string::npos) << unknown;
            EXPECT_NE(unknown.find("frames[0].targets[0].servo"), std::string::npos) << unknown;
            EXPECT_NE(unknown.find("R_KNE"), std::string::npos) << unknown;
            EXPECT_NE(unknown.find("R_KNEE"), std::string::npos) << unknown;  // lists the known names

            const std::string zero = error_of("frames:\n  - duration: 0\n    targets: []\n");
            EXPECT_NE(zero.find("frames[0].duration"), std::string::npos) << zero;

            const std::string typo =
                error_of("frames:\n  - duration: 1\n    targets:\n      - {servo: R_KNEE, postion: 0, gain: 1}\n");
            EXPECT_NE(typo.find("frames[0].targets[0].position"), std::string::npos)
                << typo;  // the misspelt key leaves it missing

            EXPECT_NE(error_of("frames: []\n").find("at least one frame"), std::string::npos);
            EXPECT_NE(error_of("frame: []\n").find("frames"), std::string::npos);
            const std::string torque = error_of(
                "frames:\n  - duration: 1\n    targets:\n      - {servo: R_KNEE, position: 0, gain: 1, torque: 100}\n");
            EXPECT_NE(torque.find("torque"), std::string::npos) << torque;
        }

        TEST(ScriptConfig, EveryKeyButTorqueIsGivenAndListsAreBounded) {
            EXPECT_EQ(error_of("frames:\n  - duration: 1\n    targets:\n      - {servo: R_KNEE, position: 0}\n"),
                      "Bad.yaml: frames[0].targets[0].gain: missing; expected a number");
            EXPECT_EQ(error_of("frames:\n  - duration: 1\n"),
                      "Bad.yaml: frames[0].targets: missing; expected a sequence");
            EXPECT_EQ(error_of("frames:\n  - duration:\n    targets: []\n"),
                      "Bad.yaml: frames[0].duration: no value; expected a number (s)");
            std::string many = "frames:\n";
            for (int i = 0; i < 1001; ++i) {
                many += "  - {duration: 1, targets: []}\n";
            }
            EXPECT_EQ(error_of(many), "Bad.yaml: frames: expected at most 1000 elements, got 1001");
        }

        TEST(ScriptConfig, FindsTheMostSpecificFile) {
            const std::filesystem::path root = std::filesystem::temp_directory_path() / "kestrel_script_find";
            std::filesystem::remove_all(root);
            std::filesystem::create_directories(root / "sim");
            std::ofstream(root / "Stand.yaml") << "frames: [{duration: 1, targets: []}]\n";
            std::ofstream(root / "sim" / "Kick.yaml") << "frames: [{duration: 1, targets: []}]\n";
            std::ofstream(root / "Kick.yaml") << "frames: [{duration: 1, targets: []}]\n";
            const std::array<std::filesystem::path, 2> dirs{root / "sim", root};
            EXPECT_EQ(find_script("Kick", dirs), root / "sim" / "Kick.yaml");
            EXPECT_EQ(find_script("Stand", dirs), root / "Stand.yaml");
            EXPECT_THROW((void)find_script("Dab", dirs), config::Error);
            EXPECT_EQ(load_script(root / "Stand.yaml", NAMES).name, "Stand");
            std::filesystem::remove_all(root);
        }

    }  // namespace
}  // namespace kestrel::script
