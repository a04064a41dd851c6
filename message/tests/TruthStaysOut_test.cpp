// SPDX-License-Identifier: MIT
// Truth stays out of the robot: no robot module or role reads the simulator's ground truth
// (message::platform::GroundTruth, CameraGroundTruth). Only the simulator platform, which produces it, evaluation
// code (tests, tools, a role's judge) and stand-ins whose names say so may name it.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace kestrel::message {
    namespace {

        namespace fs = std::filesystem;

        bool identifier_char(char c) {
            return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
        }

        /// True when `text` names a ground-truth message type as a word: GroundTruth or CameraGroundTruth, not
        /// part of a longer name (GroundTruthStandIn does not count).
        bool names_truth(const std::string& text) {
            const std::string word = "GroundTruth";
            for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
                const std::size_t end = at + word.size();
                if (end < text.size() && identifier_char(text[end])) {
                    continue;
                }
                std::size_t begin = at;
                if (begin >= 6 && text.compare(begin - 6, 6, "Camera") == 0) {
                    begin -= 6;
                }
                if (begin == 0 || !identifier_char(text[begin - 1])) {
                    return true;
                }
            }
            return false;
        }

        /// True for the files allowed to read the truth, by their place in the tree (relative to the root).
        bool may_read_truth(const fs::path& relative) {
            const std::string path = relative.generic_string();
            if (path.rfind("module/platform/Simulator/", 0) == 0) {
                return true;  // the producer
            }
            for (const auto& part : relative) {
                if (part == "tests" || part == "tools") {
                    return true;  // evaluation code
                }
            }
            const std::string name = relative.filename().string();
            return path.rfind("roles/", 0) == 0 &&
                   (name.find("StandIn") != std::string::npos || name.find("Judge") != std::string::npos);
        }

        /// The robot's sources (modules and roles) that name the truth without being allowed to.
        std::vector<std::string> offenders(const fs::path& root) {
            std::vector<std::string> out;
            for (const char* area : {"module", "roles"}) {
                if (!fs::exists(root / area)) {
                    continue;
                }
                for (const auto& entry : fs::recursive_directory_iterator(root / area)) {
                    const fs::path& p = entry.path();
                    if (!entry.is_regular_file() || (p.extension() != ".cpp" && p.extension() != ".hpp")) {
                        continue;
                    }
                    const fs::path relative = fs::relative(p, root);
                    if (may_read_truth(relative)) {
                        continue;
                    }
                    std::ifstream in(p);
                    std::stringstream text;
                    text << in.rdbuf();
                    if (names_truth(text.str())) {
                        out.push_back(relative.generic_string());
                    }
                }
            }
            return out;
        }

        TEST(TruthStaysOut, TheRuleSeesAReactionOnTheTruth) {
            EXPECT_TRUE(names_truth("on<Trigger<Sensors>, With<message::platform::GroundTruth>>()"));
            EXPECT_TRUE(names_truth("using Truth = platform::CameraGroundTruth;"));
            EXPECT_FALSE(names_truth("plant.install<GroundTruthStandIn>();"));
            EXPECT_FALSE(names_truth("struct MyGroundTruth {};"));
            EXPECT_TRUE(names_truth("GroundTruth"));
            EXPECT_TRUE(may_read_truth("module/platform/Simulator/src/Simulator.cpp"));
            EXPECT_TRUE(may_read_truth("module/skill/GetUp/tests/GetUpScenario.hpp"));
            EXPECT_TRUE(may_read_truth("roles/demo/GroundTruthStandIn.hpp"));
            EXPECT_TRUE(may_read_truth("roles/demo/DemoJudge.hpp"));
            EXPECT_FALSE(may_read_truth("module/input/SensorFilter/src/SensorFilter.cpp"));
            EXPECT_FALSE(may_read_truth("roles/demo/main.cpp"));
        }

        TEST(TruthStaysOut, NoRobotModuleOrRoleReadsTheSimulatorsTruth) {
            const fs::path root = KESTREL_SOURCE_DIR;
            ASSERT_TRUE(fs::exists(root / "module")) << root << " is not the source tree";
            const auto bad = offenders(root);
            std::string list;
            for (const auto& f : bad) {
                list += "\n  " + f;
            }
            EXPECT_TRUE(bad.empty())
                << "these robot sources name GroundTruth or CameraGroundTruth; only the Simulator, "
                   "evaluation code (tests/, tools/, a role's *Judge*) and *StandIn* files may:"
                << list;
        }

    }  // namespace
}  // namespace kestrel::message
