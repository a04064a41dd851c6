// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

TEST(DirectorStress, placeholder_until_written) {
    GTEST_FAIL() << "the multi-threaded stress test is not written yet";
}
