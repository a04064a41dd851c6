// SPDX-License-Identifier: MIT
// The kick from a ball that is not where the script expects it, the fast subset (the full grid is
// KickPlacement_slow_test): one seeded placement per foot within +-3 cm of the nominal spot, through the Director on
// the simulated NUgus; the ball must go at least 2 m forward and the robot stay up.
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "KickScenario.hpp"

namespace kestrel::module::skill {
    namespace {

        TEST(KickPlacement, OneSeededPlacementPerFoot) {
            std::mt19937 rng(7);
            std::uniform_real_distribution<double> offset(-0.03, 0.03);
            for (const bool left : {false, true}) {
                const test::Placement p{left, 0.22 + offset(rng), offset(rng)};
                const test::KickOutcome out = test::kick_from(p, left ? 42 : 41);
                std::cout << (left ? "left" : "right") << " foot, ball " << p.forward << " m ahead, " << p.left
                          << " m left of the sole: moved " << out.moved.transpose() << " m\n";
                EXPECT_TRUE(out.kicked);
                EXPECT_FALSE(out.fell) << (left ? "left" : "right");
                EXPECT_GE(out.moved.x(), 2.0) << (left ? "left" : "right");
            }
        }

    }  // namespace
}  // namespace kestrel::module::skill
