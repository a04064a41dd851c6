// SPDX-License-Identifier: MIT
#include "kestrel/robot/RobotFolder.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include <unistd.h>

#include <gtest/gtest.h>

#include "kestrel/framework/TempFolder.hpp"

namespace kestrel::robot {
    namespace {

        const std::filesystem::path SOURCE_ROBOTS = std::filesystem::path(KESTREL_SOURCE_DIR) / "robot";

        using kestrel::testing::TempFolder;

        /// Sets $KESTREL_ROBOT_DIR (or unsets it for an empty value) for one test and puts it back afterwards.
        struct RobotDirVariable {
            std::optional<std::string> before;
            explicit RobotDirVariable(const std::string& value) {
                if (const char* v = std::getenv(ROBOT_DIR_VARIABLE)) {
                    before = v;
                }
                set(value);
            }
            ~RobotDirVariable() { set(before.value_or("")); }
            RobotDirVariable(const RobotDirVariable&)            = delete;
            RobotDirVariable& operator=(const RobotDirVariable&) = delete;
            static void set(const std::string& value) {
                if (value.empty()) {
                    ::unsetenv(ROBOT_DIR_VARIABLE);
                } else {
                    ::setenv(ROBOT_DIR_VARIABLE, value.c_str(), 1);
                }
            }
        };

        /// The NUgus' data files copied into `robots`/nugus.
        std::filesystem::path copy_nugus(const std::filesystem::path& robots) {
            const std::filesystem::path to = robots / "nugus";
            std::filesystem::create_directories(to);
            for (const char* file : {"robot.yaml", "nugus.urdf", "servos.yaml", "camera.yaml"}) {
                std::filesystem::copy_file(SOURCE_ROBOTS / "nugus" / file, to / file);
            }
            return to;
        }

        /// What a command prints on stdout (its first line), run by the shell.
        std::string first_line_of(const std::string& command) {
            FILE* pipe = ::popen(command.c_str(), "r");
            if (pipe == nullptr) {
                return "<popen failed>";
            }
            std::array<char, 4096> line{};
            const bool got = std::fgets(line.data(), static_cast<int>(line.size()), pipe) != nullptr;
            ::pclose(pipe);
            std::string out = got ? line.data() : "";
            if (!out.empty() && out.back() == '\n') {
                out.pop_back();
            }
            return out;
        }

        TEST(RobotFolder, TheEnvironmentVariableComesFirst) {
            const TempFolder temp("robot_folder_env");
            const auto copy = copy_nugus(temp.path);
            {
                const RobotDirVariable variable(temp.path.string());
                EXPECT_EQ(find_robot("nugus"), copy);
                EXPECT_EQ(robot_search_path().front().folder, temp.path);
            }
            // unset again: found elsewhere
            EXPECT_NE(find_robot("nugus"), copy);
        }

        TEST(RobotFolder, AVariableWithoutTheRobotFallsThrough) {
            const TempFolder temp("robot_folder_empty");
            const RobotDirVariable variable(temp.path.string());
            EXPECT_TRUE(std::filesystem::is_regular_file(find_robot("nugus") / "robot.yaml"));
        }

        TEST(RobotFolder, TheBuildTreeBesideTheExecutableComesNext) {
            // the test runs from <build>/tests; the build links <build>/share/kestrel/robot to the source robot/
            const RobotDirVariable unset("");
            const std::filesystem::path exe    = std::filesystem::read_symlink("/proc/self/exe");
            const std::filesystem::path shared = exe.parent_path().parent_path() / "share/kestrel/robot";
            ASSERT_EQ(robot_search_path()[1].folder, shared);
            EXPECT_EQ(find_robot("nugus"), shared / "nugus");
            EXPECT_TRUE(std::filesystem::equivalent(find_robot("nugus"), SOURCE_ROBOTS / "nugus"));
        }

        TEST(RobotFolder, NotFoundListsEveryPlaceTried) {
            const TempFolder temp("robot_folder_none");
            const RobotDirVariable variable(temp.path.string());
            try {
                find_robot("walker");
                FAIL() << "found a robot that does not exist";
            } catch (const RobotNotFound& e) {
                const std::string what   = e.what();
                const auto places        = robot_search_path();
                const std::string expect = "robot 'walker' not found; looked in:\n  $KESTREL_ROBOT_DIR: " +
                                           (temp.path / "walker/robot.yaml").string() +
                                           " does not exist\n  share/kestrel/robot above the executable: " +
                                           (places[1].folder / "walker/robot.yaml").string() +
                                           " does not exist\n  the source tree this build was configured from: " +
                                           (SOURCE_ROBOTS / "walker/robot.yaml").string() + " does not exist";
                EXPECT_EQ(what, expect);
            }
            // a name is one folder name, never a path
            EXPECT_THROW(find_robot("../robot/nugus"), RobotNotFound);
            EXPECT_THROW(find_robot(""), RobotNotFound);
            EXPECT_THROW(find_robot(".."), RobotNotFound);
        }

        TEST(RobotFolder, ABuiltExecutableFindsTheRobotFromAnyWorkingDirectory) {
            // the build's own tool, run from / with no variable set, finds the build tree's robots
            const std::string tool = KESTREL_FIND_ROBOT;
            const std::filesystem::path build_robots =
                std::filesystem::path(tool).parent_path().parent_path() / "share/kestrel/robot";
            EXPECT_EQ(first_line_of("cd / && env -u KESTREL_ROBOT_DIR '" + tool + "' nugus"),
                      (build_robots / "nugus").string());

            // the same executable in an installed layout <prefix>/bin next to <prefix>/share/kestrel/robot finds
            // the installed copy, not the build's
            const TempFolder prefix("robot_folder_prefix");
            std::filesystem::create_directories(prefix.path / "bin");
            std::filesystem::copy_file(tool, prefix.path / "bin/kestrel_find_robot");
            const auto installed = copy_nugus(prefix.path / "share/kestrel/robot");
            EXPECT_EQ(first_line_of("cd / && env -u KESTREL_ROBOT_DIR '" +
                                    (prefix.path / "bin/kestrel_find_robot").string() + "' nugus"),
                      installed.string());

            // and the variable still wins over both
            const TempFolder other("robot_folder_other");
            const auto chosen = copy_nugus(other.path);
            EXPECT_EQ(first_line_of("cd / && KESTREL_ROBOT_DIR='" + other.path.string() + "' '" +
                                    (prefix.path / "bin/kestrel_find_robot").string() + "' nugus"),
                      chosen.string());
        }

    }  // namespace
}  // namespace kestrel::robot
