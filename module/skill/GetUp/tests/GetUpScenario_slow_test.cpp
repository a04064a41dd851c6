// SPDX-License-Identifier: MIT
// The get-up test for the back: ten seeds (heading, tilt, joint pose and the simulator's seed); the NUgus
// must stand within StandUpBack's length + 1 s, and still stand 1 s later, in at least 9 of 10. The front and side
// cases join once StandUpFront is tuned (docs/motion.md).
#include <iostream>

#include <gtest/gtest.h>

#include "GetUpScenario.hpp"

namespace kestrel::module::skill {
    namespace {

        TEST(GetUpSeeds, FromTheBackStandsInNineOfTenSeeds) {
            int stood = 0;
            for (std::uint64_t seed = 1; seed <= 10; ++seed) {
                const test::Outcome out = test::get_up(test::Lying::BACK, seed);
                std::cout << test::describe(test::Lying::BACK, seed, out) << "\n";
                stood += out.stood ? 1 : 0;
            }
            EXPECT_GE(stood, 9);
        }

    }  // namespace
}  // namespace kestrel::module::skill
