// SPDX-License-Identifier: MIT
// The get-up test: twenty seeds (heading, tilt, joint pose and the simulator's seed) from the front, the
// back and each side; the NUgus must stand within the scripts' length + 1 s, and still stand 1 s later, in at least
// 18 of 20 for each. The log ends each case with its count.
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "GetUpScenario.hpp"

namespace kestrel::module::skill {
    namespace {

        class GetUpSeeds : public ::testing::TestWithParam<test::Lying> {};

        constexpr std::uint64_t SEEDS   = 20;  ///< seeds 1..SEEDS for each case
        constexpr int REQUIRED_TO_STAND = 18;  ///< of SEEDS

        TEST_P(GetUpSeeds, StandsInEighteenOfTwentySeeds) {
            int stood = 0;
            for (std::uint64_t seed = 1; seed <= SEEDS; ++seed) {
                const test::Outcome out = test::get_up(GetParam(), seed);
                std::cout << test::describe(GetParam(), seed, out) << "\n";
                stood += out.stood ? 1 : 0;
            }
            std::cout << test::name(GetParam()) << ": stood in " << stood << " of " << SEEDS << " seeds\n";
            EXPECT_GE(stood, REQUIRED_TO_STAND) << test::name(GetParam()) << ": stood in " << stood << " of " << SEEDS;
        }

        INSTANTIATE_TEST_SUITE_P(
            Lyings,
            GetUpSeeds,
            ::testing::Values(test::Lying::FRONT, test::Lying::BACK, test::Lying::LEFT_SIDE, test::Lying::RIGHT_SIDE),
            [](const auto& p) { return std::string(test::name(p.param)); });

    }  // namespace
}  // namespace kestrel::module::skill
