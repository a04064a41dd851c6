// SPDX-License-Identifier: MIT
#include "kestrel/sim/Urdf.hpp"

#include <gtest/gtest.h>

namespace kestrel::sim {
    namespace {
        TEST(Urdf, Placeholder) { EXPECT_TRUE(false) << "write me"; }
    }  // namespace
}  // namespace kestrel::sim
