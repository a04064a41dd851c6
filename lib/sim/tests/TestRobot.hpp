// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/SimRobot.hpp"
#include "kestrel/robot/RobotLoader.hpp"

/// The lib/sim tests' robot: the NUgus, read from its robot folder like any other robot. The library itself knows
/// no robot; only its tests use robot/ (robot/common/tests builds a world of a different robot).
namespace kestrel::sim::test {

    /// The NUgus URDF in the folder kestrel::robot::find_robot("nugus") finds; nullopt when there is none (tests
    /// then skip).
    inline std::optional<std::filesystem::path> nugus_urdf() {
        try {
            return nugus::robot_files().urdf;
        } catch (const std::exception&) {
            return std::nullopt;
        }
    }

    /// The robot of the folder holding `urdf` (the NUgus for nugus_urdf()).
    inline RobotSpec nugus_robot(const std::filesystem::path& urdf) {
        return robot::load_robot(urdf.parent_path());
    }

    /// The NUgus stand pose in ServoID order (kestrel::nugus::stand_pose).
    inline std::vector<double> nugus_stand_pose() {
        return nugus::stand_pose();
    }

}  // namespace kestrel::sim::test

namespace kestrel::sim {
    using test::nugus_robot;
    using test::nugus_stand_pose;
}  // namespace kestrel::sim

#define KESTREL_NUGUS_OR_SKIP(var)                                            \
    const auto var##_found = ::kestrel::sim::test::nugus_urdf();              \
    if (!var##_found) {                                                       \
        GTEST_SKIP() << "no NUgus robot folder (kestrel::robot::find_robot)"; \
    }                                                                         \
    const std::filesystem::path& var = *var##_found  // NOLINT(bugprone-macro-parentheses): var is the declared name
