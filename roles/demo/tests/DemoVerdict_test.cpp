// SPDX-License-Identifier: MIT
#include "DemoVerdict.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace kestrel::demo {
    namespace {

        using ::testing::HasSubstr;
        using ::testing::StartsWith;

        Outcome kicked(double travel, int falls = 0) {
            Outcome o;
            o.kicked      = true;
            o.struck      = true;
            o.ball_travel = travel;
            o.falls       = falls;
            return o;
        }

        TEST(DemoVerdict, KickedOnlyWhenTheBallMovedWithoutAFall) {
            const Verdict v = judge(kicked(4.3), PlayReport{true, false, ""}, 120.0);
            EXPECT_EQ(v.headline, "stood, walked to the ball, faced the goal and kicked");
            EXPECT_EQ(v.status, 0);
        }

        TEST(DemoVerdict, APlayThatSaysDoneWhileTheBallStaysIsAFailure) {
            Outcome still;
            still.kicked    = true;  // the play said Done
            const Verdict v = judge(still, PlayReport{true, false, ""}, 120.0);
            EXPECT_EQ(v.headline, "failed: the play reported its kick done but the ball moved 0.00 m");
            EXPECT_EQ(v.status, 1);
            // struck (a nudge past 0.3 m/s) but hardly moved: not a kick either
            const Verdict nudge = judge(kicked(0.05), PlayReport{true, false, ""}, 120.0);
            EXPECT_THAT(nudge.headline, StartsWith("failed:"));
            EXPECT_EQ(nudge.status, 1);
        }

        TEST(DemoVerdict, AFailedPlaySaysWhy) {
            const Verdict v = judge(Outcome{}, PlayReport{true, true, "Kick: KickLeft.yaml: missing"}, 120.0);
            EXPECT_EQ(v.headline,
                      "failed: the play could not kick (Kick: KickLeft.yaml: missing); the ball moved 0.00 m");
            EXPECT_EQ(v.status, 1);
        }

        TEST(DemoVerdict, AFallOrNoKickInTimeIsAFailure) {
            const Verdict fell = judge(kicked(3.0, 2), PlayReport{true, false, ""}, 120.0);
            EXPECT_EQ(fell.headline, "failed: kicked, but the robot fell 2 times");
            EXPECT_EQ(fell.status, 1);
            const Verdict late = judge(Outcome{}, PlayReport{}, 0.5);
            EXPECT_EQ(late.headline, "failed: did not get to kick within 0.5 s");
            EXPECT_EQ(late.status, 1);
            EXPECT_THAT(late.headline, ::testing::Not(HasSubstr("kicked")));
        }

    }  // namespace
}  // namespace kestrel::demo
