// SPDX-License-Identifier: MIT
// The get-up test: ten seeds (heading, tilt, joint pose and the simulator's seed) from the front, the back
// and each side; the NUgus must stand within the scripts' length + 1 s, and still stand 1 s later, in at least 9 of
// 10 for each.
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "GetUpScenario.hpp"

namespace kestrel::module::skill {
    namespace {

        class GetUpSeeds : public ::testing::TestWithParam<test::Lying> {};

        TEST_P(GetUpSeeds, StandsInNineOfTenSeeds) {
            int stood = 0;
            for (std::uint64_t seed = 1; seed <= 10; ++seed) {
                const test::Outcome out = test::get_up(GetParam(), seed);
                std::cout << test::describe(GetParam(), seed, out) << "\n";
                stood += out.stood ? 1 : 0;
            }
            EXPECT_GE(stood, 9);
        }

        INSTANTIATE_TEST_SUITE_P(
            Lyings,
            GetUpSeeds,
            ::testing::Values(test::Lying::FRONT, test::Lying::BACK, test::Lying::LEFT_SIDE, test::Lying::RIGHT_SIDE),
            [](const auto& p) { return std::string(test::name(p.param)); });

    }  // namespace
}  // namespace kestrel::module::skill
