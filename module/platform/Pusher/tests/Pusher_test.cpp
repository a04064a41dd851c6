// SPDX-License-Identifier: MIT
// The Pusher and the pushes a robot must survive (seeded, realistic sensor noise): a push below the threshold leaves
// the standing and the walking robot up, by its own Stability and by the truth; a push above it makes the robot
// fall, detect the fall from its sensors (FALLEN), get up (GetUp, Done on measured STANDING) and carry on: the
// walking robot walks again, the standing one stands. Thresholds: PushScenario_slow_test and the README.
#include "Pusher.hpp"

#include <gtest/gtest.h>

#include "PushTrial.hpp"

namespace kestrel::scenario {
    namespace {

        constexpr std::uint64_t SEED      = 7;
        const Eigen::Vector3d FROM_BEHIND = Eigen::Vector3d::UnitX();  // the robot faces +x of the field
        const Eigen::Vector3d WALK        = Eigen::Vector3d(0.15, 0.0, 0.0);

        TEST(Pusher, StartsAPushAtItsTimeAndRefusesAnImpossibleOne) {
            Scenario s(SEED, Eigen::Vector3d::Zero());
            s.run_for(0.5);
            auto late      = std::make_unique<module::platform::Push>();
            late->force_f  = Eigen::Vector3d(10.0, 0.0, 0.0);
            late->duration = 0.05;
            late->at       = s.now() + std::chrono::milliseconds(300);
            s.emit(std::move(late));
            auto absurd      = std::make_unique<module::platform::Push>();
            absurd->force_f  = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
            absurd->duration = 0.1;
            absurd->at       = s.now();
            s.emit(std::move(absurd));
            s.run_for(0.5);
            EXPECT_TRUE(s.player->said("0.500 Pusher: push refused:")) << s.player->text();
            EXPECT_TRUE(s.player->said("0.800 Pusher: push 10 N for 0.05 s, impulse 0.5 N s")) << s.player->text();
        }

        TEST(Pusher, StandingRobotStaysUpBelowTheThresholdAndGetsUpAboveIt) {
            const PushOutcome below = push_trial(SEED, Eigen::Vector3d::Zero(), FROM_BEHIND, 1.5);
            EXPECT_TRUE(below.stayed_up()) << below.events;
            const PushOutcome above = push_trial(SEED, Eigen::Vector3d::Zero(), FROM_BEHIND, 8.0);
            EXPECT_TRUE(above.truth_fell) << above.events;
            EXPECT_TRUE(above.detected_fall) << above.events;
            EXPECT_TRUE(above.stood_again) << above.events;
            // GetUp waited for the fall to rest: its first script was the right one
            EXPECT_EQ(above.get_up_attempts, 1) << above.events;
            EXPECT_TRUE(above.standing_at_end) << above.events;
            // the servos that pressed on the floor while it got up are no leg fault
            EXPECT_FALSE(above.leg_fault) << above.events;
        }

        TEST(Pusher, WalkingRobotStaysUpBelowTheThresholdAndGetsUpAndWalksOnAboveIt) {
            const PushOutcome below = push_trial(SEED, WALK, FROM_BEHIND, 1.5);
            EXPECT_TRUE(below.stayed_up()) << below.events;
            const PushOutcome above = push_trial(SEED, WALK, FROM_BEHIND, 8.0);
            EXPECT_TRUE(above.truth_fell) << above.events;
            EXPECT_TRUE(above.detected_fall) << above.events;
            EXPECT_TRUE(above.stood_again) << above.events;
            EXPECT_EQ(above.get_up_attempts, 1) << above.events;
            EXPECT_GT(above.walked_after, 0.15) << above.events;
            EXPECT_FALSE(above.leg_fault) << above.events;
        }

    }  // namespace
}  // namespace kestrel::scenario
