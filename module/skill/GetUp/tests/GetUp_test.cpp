// SPDX-License-Identifier: MIT
// GetUp through the Director on the simulated NUgus (Simulator, SensorFilter, Servos, Script, GetUp in one stepped
// plant), laid on its front, back or a side with a seeded heading, tilt and joint pose and the seed's sensor noise:
// the sensor filter measures FALLEN, GetUp plays StandUpFront from the front and StandUpBack from the back (a side
// rolls over first), STANDING is measured only after the last script has played and GetUp is Done only then; the
// robot must stand within the scripts' length + 1 s. A robot too weak to get up never reports STANDING.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "GetUpScenario.hpp"

namespace kestrel::module::skill {
    namespace {

        using test::Lying;

        /// The time in an event "... at t".
        double time_of(const std::string& event) {
            return std::stod(event.substr(event.rfind(' ') + 1));
        }

        // how the robot lies comes from the measured specific force (world up in {t}), whatever Rwt says
        TEST(LyingFrom, TheSpecificForceDecidesWhichWayIsUp) {
            const Eigen::Matrix3d wrong = Eigen::Matrix3d::Identity();  // an attitude estimate that says upright
            EXPECT_EQ(lying_from(Eigen::Vector3d(-9.81, 0.3, -0.2), wrong), filter::Lying::FRONT);
            EXPECT_EQ(lying_from(Eigen::Vector3d(9.7, -0.4, 0.5), wrong), filter::Lying::BACK);
            EXPECT_EQ(lying_from(Eigen::Vector3d(0.2, -9.8, 0.1), wrong), filter::Lying::LEFT_SIDE);
            EXPECT_EQ(lying_from(Eigen::Vector3d(0.2, 9.8, 0.1), wrong), filter::Lying::RIGHT_SIDE);
            EXPECT_EQ(lying_from(Eigen::Vector3d(0.0, 0.0, -9.81), wrong), filter::Lying::UPSIDE_DOWN);
            EXPECT_EQ(lying_from(Eigen::Vector3d(1.0, 0.5, 9.7), wrong), filter::Lying::UPRIGHT);
        }

        // in free fall (under half of g) the accelerometer says nothing: the attitude estimate decides
        TEST(LyingFrom, FallsBackToTheAttitudeEstimateWithoutGravity) {
            const Eigen::Matrix3d Rwt_front = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
            EXPECT_EQ(lying_from(Eigen::Vector3d(0.0, 0.0, 3.0), Rwt_front), filter::Lying::FRONT);
            EXPECT_EQ(lying_from(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()), filter::Lying::UPRIGHT);
        }

        class GetUpCase : public ::testing::TestWithParam<Lying> {};

        TEST_P(GetUpCase, PlaysTheScriptForHowItLiesThenReportsStanding) {
            const test::Outcome out = test::get_up(GetParam(), 1);
            const std::string what  = test::describe(GetParam(), 1, out);
            std::cout << what << "\n";

            // the scripts played, in order, the measured FALLEN before and STANDING after them
            std::vector<std::string> played;
            double last_script_start = -1.0;
            for (const auto& e : out.events) {
                if (e.rfind("play ", 0) == 0) {
                    played.push_back(e.substr(5, e.find(' ', 5) - 5));
                    last_script_start = time_of(e);
                }
            }
            // the front and back get-up scripts directly, a side rolls first
            EXPECT_EQ(played, test::scripts_for(GetParam())) << what;
            // the robot stands within the scripts' length + 1 s and still stands 1 s later
            EXPECT_TRUE(out.stood) << what;
            const auto fallen = std::find_if(out.events.begin(), out.events.end(), [](const std::string& e) {
                return e.rfind("stability FALLEN", 0) == 0;
            });
            ASSERT_NE(fallen, out.events.end()) << what;
            EXPECT_LE(time_of(*fallen), 0.02) << what;
            ASSERT_FALSE(out.stability.empty());
            EXPECT_EQ(out.stability.back(), "STANDING") << what;
            // STANDING only once the last script has run its full length
            const auto standing = std::find_if(out.events.rbegin(), out.events.rend(), [](const std::string& e) {
                return e.rfind("stability STANDING", 0) == 0;
            });
            ASSERT_NE(standing, out.events.rend()) << what;
            EXPECT_GE(time_of(*standing) - last_script_start, test::script_length(played.back()) - 0.011) << what;
            // and GetUp was Done only once the sensors said so
            const auto done = std::find_if(
                out.events.begin(), out.events.end(), [](const std::string& e) { return e.rfind("done at", 0) == 0; });
            ASSERT_NE(done, out.events.end()) << what;
            EXPECT_GE(time_of(*done), time_of(*standing) - 1e-9) << what;
        }

        TEST(GetUp, AFailedGetUpIsNeverReportedAsStanding) {
            // servos at a fifth of their torque: the robot cannot lift itself, whatever the scripts say
            const test::Outcome out = test::get_up(Lying::BACK, 5, test::default_scripts(), 0.2, 14.0);
            const std::string what  = test::describe(Lying::BACK, 5, out);
            std::cout << what << "\n";
            ASSERT_FALSE(out.stood) << what;
            // the scripts played and ended, yet the sensors never measured STANDING and GetUp never said Done
            int played = 0;
            for (const auto& e : out.events) {
                played += e.rfind("play StandUpBack", 0) == 0 ? 1 : 0;
                EXPECT_NE(e.rfind("done at", 0), 0U) << what;
            }
            EXPECT_EQ(played, 3) << "three attempts, then it waits to be stood up; " << what;
            EXPECT_TRUE(std::find(out.stability.begin(), out.stability.end(), "STANDING") == out.stability.end())
                << what;
            ASSERT_FALSE(out.stability.empty());
            EXPECT_EQ(out.stability.back(), "FALLEN") << what;
            EXPECT_TRUE(std::any_of(out.events.begin(), out.events.end(), [](const std::string& e) {
                return e.rfind("gave up at", 0) == 0;
            })) << what;
        }

        INSTANTIATE_TEST_SUITE_P(Lyings,
                                 GetUpCase,
                                 ::testing::Values(Lying::FRONT, Lying::BACK, Lying::LEFT_SIDE, Lying::RIGHT_SIDE),
                                 [](const auto& p) { return std::string(test::name(p.param)); });

    }  // namespace
}  // namespace kestrel::module::skill
