// SPDX-License-Identifier: MIT
#include "kestrel/math/Trajectory.hpp"

#include <array>
#include <stdexcept>

#include <gtest/gtest.h>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::math {
    namespace {

        std::array<PoseWaypoint, 3> swing_like() {
            std::array<PoseWaypoint, 3> w{};
            w[0].time     = 0.0;
            w[0].position = {-0.1, -0.27, 0.0};
            w[1].time     = 0.128;
            w[1].position = {0.0, -0.27, 0.085};
            w[1].velocity = {0.3, 0.0, 0.0};
            w[1].rpy      = {0.0, 0.0, 0.05};
            w[2].time     = 0.32;
            w[2].position = {0.1, -0.27, 0.0};
            w[2].rpy      = {0.0, 0.0, 0.1};
            return w;
        }

        TEST(Trajectory, HitsEveryWaypointPose) {
            const auto w = swing_like();
            const Trajectory tr(w);
            for (const PoseWaypoint& p : w) {
                EXPECT_LT((tr.position(p.time) - p.position).norm(), 1e-12) << p.time;
                EXPECT_LT((tr.rpy(p.time) - p.rpy).norm(), 1e-12) << p.time;
                EXPECT_LT((tr.velocity(p.time) - p.velocity).norm(), 1e-9) << p.time;
                const Eigen::Isometry3d H = tr.pose(p.time);
                EXPECT_TRUE(H.linear().isApprox(rpy_to_rotation(p.rpy), 1e-12));
            }
            EXPECT_NEAR(tr.velocity(0.32).norm(), 0.0, 1e-9);  // lands with zero velocity
        }

        TEST(Trajectory, ContinuousVelocityAcrossTheApex) {
            const Trajectory tr(swing_like());
            const double e = 1e-9;
            EXPECT_LT((tr.velocity(0.128 - e) - tr.velocity(0.128 + e)).norm(), 1e-6);
            EXPECT_LT((tr.acceleration(0.128 - e) - tr.acceleration(0.128 + e)).norm(), 1e-3);
        }

        TEST(Trajectory, RejectsTooFewWaypoints) {
            const std::array<PoseWaypoint, 1> one{};
            EXPECT_THROW(Trajectory{one}, std::invalid_argument);
        }

    }  // namespace
}  // namespace kestrel::math
