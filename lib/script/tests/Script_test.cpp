// SPDX-License-Identifier: MIT
#include "kestrel/script/Script.hpp"

#include <array>
#include <stdexcept>

#include <gtest/gtest.h>

namespace kestrel::script {
    namespace {

        Script two_frames() {
            Script s;
            s.name = "test";
            s.frames.push_back(
                Frame{std::chrono::duration<double>(1.0), {Target{0, 1.0, 5.0, 1.0}, Target{2, -1.0, 8.0, 0.5}}});
            s.frames.push_back(Frame{std::chrono::duration<double>(0.5), {Target{0, 0.0, 12.0, 1.0}}});
            return s;
        }

        TEST(Timeline, EachFrameArrivesOnTime) {
            const std::array<double, 3> start{0.2, 0.7, 0.0};
            const Timeline tl(two_frames(), start);
            ASSERT_EQ(tl.frame_count(), 2U);
            EXPECT_DOUBLE_EQ(tl.frame_end(0), 1.0);
            EXPECT_DOUBLE_EQ(tl.duration(), 1.5);
            std::array<Setpoint, 3> out{};
            tl.sample(0.0, out);
            EXPECT_DOUBLE_EQ(out[0].position, 0.2);  // starts from the measured position
            EXPECT_TRUE(out[0].active);
            EXPECT_FALSE(out[1].active);  // never listed: left to others
            tl.sample(0.5, out);
            EXPECT_NEAR(out[0].position, 0.6, 1e-12);  // halfway along the linear ramp
            EXPECT_NEAR(out[2].position, -0.5, 1e-12);
            EXPECT_DOUBLE_EQ(out[0].goal_time, 1.0);
            EXPECT_DOUBLE_EQ(out[0].goal_position, 1.0);
            EXPECT_DOUBLE_EQ(out[2].torque, 0.5);
            tl.sample(1.0, out);
            EXPECT_NEAR(out[0].position, 1.0, 1e-12);  // frame 0 reached exactly at its end
            EXPECT_NEAR(out[2].position, -1.0, 1e-12);
            tl.sample(1.25, out);
            EXPECT_NEAR(out[0].position, 0.5, 1e-12);
            EXPECT_DOUBLE_EQ(out[0].gain, 12.0);
            EXPECT_NEAR(out[2].position, -1.0, 1e-12);  // not listed in frame 1: holds its last goal and gain
            EXPECT_DOUBLE_EQ(out[2].gain, 8.0);
            tl.sample(9.0, out);
            EXPECT_NEAR(out[0].position, 0.0, 1e-12);
            EXPECT_TRUE(tl.finished(1.5));
            EXPECT_FALSE(tl.finished(1.49));
        }

        TEST(Timeline, DurationModifierScalesTime) {
            const std::array<double, 3> start{0.0, 0.0, 0.0};
            const Timeline tl(two_frames(), start, 0.5);
            EXPECT_DOUBLE_EQ(tl.duration(), 0.75);
            std::array<Setpoint, 3> out{};
            tl.sample(0.5, out);
            EXPECT_NEAR(out[0].position, 1.0, 1e-12);
            EXPECT_EQ(tl.frame_at(0.49), 0U);
            EXPECT_EQ(tl.frame_at(0.51), 1U);
        }

        TEST(Timeline, RejectsBadScripts) {
            const std::array<double, 2> two{0.0, 0.0};
            EXPECT_THROW(Timeline(two_frames(), two), std::invalid_argument);  // servo 2 out of range
            const std::array<double, 3> three{0.0, 0.0, 0.0};
            EXPECT_THROW(Timeline(two_frames(), three, 0.0), std::invalid_argument);
            Script zero             = two_frames();
            zero.frames[1].duration = std::chrono::duration<double>(0.0);
            EXPECT_THROW(Timeline(zero, three), std::invalid_argument);
        }

    }  // namespace
}  // namespace kestrel::script
