// SPDX-License-Identifier: MIT
#include "kestrel/filter/PoseHistory.hpp"

#include <gtest/gtest.h>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {
    namespace {

        using std::chrono::milliseconds;

        TEST(PoseHistory, InterpolatesBetweenNeighbours) {
            PoseHistory h;
            h.push(milliseconds(0), math::pose_from_rpy({0, 0, 0}, {0, 0, 0}));
            h.push(milliseconds(10), math::pose_from_rpy({1, 0, 0}, {0, 0, 0.2}));
            const auto mid = h.at(milliseconds(5));
            ASSERT_TRUE(mid);
            EXPECT_NEAR(mid->translation().x(), 0.5, 1e-12);
            EXPECT_NEAR(math::yaw_of(mid->linear()), 0.1, 1e-12);
            EXPECT_TRUE(h.at(milliseconds(10))->translation().isApprox(Eigen::Vector3d(1, 0, 0)));
            EXPECT_FALSE(h.at(milliseconds(11)));
            EXPECT_FALSE(h.at(milliseconds(-1)));
        }

        TEST(PoseHistory, KeepsOnlyTheNewestCapacityEntries) {
            PoseHistory h;
            for (int i = 0; i < 1000; ++i) {
                h.push(milliseconds(i), math::pose_from_rpy({double(i), 0, 0}, {0, 0, 0}));
            }
            EXPECT_EQ(h.size(), PoseHistory::CAPACITY);
            EXPECT_FALSE(h.at(milliseconds(1000 - PoseHistory::CAPACITY - 1)));
            EXPECT_NEAR(h.at(milliseconds(900))->translation().x(), 900.0, 1e-12);
            EXPECT_NEAR(h.at(std::chrono::microseconds(990500))->translation().x(), 990.5, 1e-9);
        }

        TEST(PoseHistory, ATimeJumpBackwardsStartsOver) {
            PoseHistory h;
            h.push(milliseconds(100), Eigen::Isometry3d::Identity());
            h.push(milliseconds(110), Eigen::Isometry3d::Identity());
            h.push(milliseconds(5), Eigen::Isometry3d::Identity());
            EXPECT_EQ(h.size(), 1U);
            EXPECT_FALSE(h.at(milliseconds(105)));
        }

    }  // namespace
}  // namespace kestrel::filter
