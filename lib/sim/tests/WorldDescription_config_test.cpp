// SPDX-License-Identifier: MIT
#include "kestrel/sim/WorldDescription_config.hpp"

#include <gtest/gtest.h>

#include "kestrel/config/Config.hpp"

namespace kestrel::sim {
    namespace {

        WorldDescription parse(const std::string& yaml) {
            return config::read<WorldDescription>(config::Document::partial_from_string(yaml, "World.yaml"));
        }

        std::string rejection(const std::string& yaml) {
            try {
                parse(yaml);
            } catch (const config::Error& e) {
                return e.what();
            }
            return "";
        }

        TEST(WorldDescriptionConfig, TheRoleFileReads) {
            const auto w = load_world(std::filesystem::path(KESTREL_SOURCE_DIR) / "roles/sim/config/World.yaml");
            EXPECT_EQ(w.field.length, 9.0);
            EXPECT_FALSE(w.robots.empty());
            EXPECT_EQ(w.timestep, 0.002);
        }

        TEST(WorldDescriptionConfig, ReadsEveryPart) {
            const auto w = parse(R"(
field: {length: 7, width: 5, penalty_area_width: 4}
ball: {radius: 0.07, mass: 0.15}
ball_position: [1, 2, 0.07]
robots:
  - {prefix: red1_, team: red, pose: [-1, 0, 0]}
  - {prefix: blue1_, team: blue, pose: [1, 0, 3.14], joints: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.5]}
timestep: 0.001
seed: 7
noise: {gyroscope: 0.01}
)");
            EXPECT_EQ(w.field.length, 7.0);
            EXPECT_EQ(w.ball.radius, 0.07);
            EXPECT_EQ(w.ball_position.y(), 2.0);
            ASSERT_EQ(w.robots.size(), 2U);
            EXPECT_EQ(w.robots[1].team, Team::BLUE);
            EXPECT_EQ(w.robots[1].pose.z(), 3.14);
            EXPECT_EQ(w.robots[1].joints.back(), 0.5);
            EXPECT_TRUE(w.robots[0].joints.empty());
            EXPECT_EQ(w.seed, 7U);
            EXPECT_EQ(w.noise.gyroscope, 0.01);
        }

        TEST(WorldDescriptionConfig, ErrorsNameTheKey) {
            EXPECT_EQ(
                rejection("field: {goal: {width: 9}}\n"),
                "World.yaml: field.goal.width: 9 m goal (9.2 m with its posts) is not narrower than the 6 m field");
            EXPECT_NE(rejection("timestep: 0.5\n").find("World.yaml: timestep"), std::string::npos);
            EXPECT_NE(rejection("robots: [{prefix: a_, team: green}]\n").find("team"), std::string::npos);
            EXPECT_NE(rejection("robots: [{prefix: a_}, {prefix: a_}]\n").find("used twice"), std::string::npos);
            EXPECT_NE(rejection("robots: [{team: red}]\n").find("prefix"), std::string::npos);
            EXPECT_NE(rejection("gravity: 3\n").find("gravity"), std::string::npos);
        }

        TEST(WorldDescriptionConfig, AWorldFileGivesEveryKeyButARobotsJoints) {
            try {
                (void)config::read<WorldDescription>(config::Document::from_string("timestep: 0.002\n", "W.yaml"));
                FAIL() << "a partial world loaded";
            } catch (const config::Error& e) {
                EXPECT_EQ(std::string(e.what()), "W.yaml: field: missing; expected a mapping");
            }
            std::string many = "robots:\n";
            for (int i = 0; i < 25; ++i) {
                many += "  - {prefix: r" + std::to_string(i) + "_, team: red, pose: [0, 0, 0]}\n";
            }
            EXPECT_EQ(rejection(many), "World.yaml: robots: expected at most 24 elements, got 25");
            EXPECT_EQ(rejection("field: {length: 1000, width: 600}\n"),
                      "World.yaml: field.length: expected 1 .. 30 m, got 1000");
            EXPECT_EQ(rejection("seed: 0640\n").find("World.yaml: seed: expected a non-negative decimal integer"), 0U);
        }

    }  // namespace
}  // namespace kestrel::sim
