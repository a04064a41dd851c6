// SPDX-License-Identifier: MIT
// The kick from every corner, edge and the centre of the +-3 cm placement square in front of each foot (18 kicks),
// through the Director on the simulated NUgus: the ball goes at least 2 m forward and the robot stays up each time.
#include <iostream>

#include <gtest/gtest.h>

#include "KickScenario.hpp"

namespace kestrel::module::skill {
    namespace {

        TEST(KickPlacementGrid, EveryPlacementWithinThreeCentimetres) {
            int good           = 0;
            int all            = 0;
            std::uint64_t seed = 300;  // a robot and its sensor noise per placement
            for (const bool left : {false, true}) {
                for (const double forward : {-0.03, 0.0, 0.03}) {
                    for (const double side : {-0.03, 0.0, 0.03}) {
                        const test::Placement p{left, 0.22 + forward, side};
                        const test::KickOutcome out = test::kick_from(p, ++seed);
                        const bool ok               = out.kicked && !out.fell && out.moved.x() >= 2.0;
                        good += ok ? 1 : 0;
                        ++all;
                        std::cout << (left ? "left " : "right") << " forward " << forward << " left " << side
                                  << ": moved " << out.moved.transpose() << " m" << (out.fell ? ", FELL" : "")
                                  << (ok ? "" : "  <- short") << "\n";
                        EXPECT_TRUE(ok) << (left ? "left" : "right") << " foot, " << forward << " m forward, " << side
                                        << " m left";
                    }
                }
            }
            std::cout << good << " of " << all << " kicks >= 2 m with the robot up\n";
        }

    }  // namespace
}  // namespace kestrel::module::skill
