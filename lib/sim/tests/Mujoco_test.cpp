// SPDX-License-Identifier: MIT
#include "../src/Mujoco.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace kestrel::sim {
    namespace {

        TEST(Mujoco, AnErrorInsideAGuardedCallBecomesASimError) {
            try {
                detail::guarded("test: a MuJoCo error", [] { mju_error("something impossible"); });
                FAIL() << "returned";
            } catch (const Error& e) {
                EXPECT_STREQ(e.what(), "test: a MuJoCo error: MuJoCo error: something impossible");
            }
            // nested guards: the inner one catches, the outer goes on
            bool inner = false;
            detail::guarded("outer", [&] {
                try {
                    detail::guarded("inner", [] { mju_error_i("inner %d", 7); });
                } catch (const Error& e) {
                    inner = std::string(e.what()) == "inner: MuJoCo error: inner 7";
                }
            });
            EXPECT_TRUE(inner);
        }

        TEST(Mujoco, AnExceptionPassesThroughAndLeavesNoGuardBehind) {
            EXPECT_THROW(detail::guarded("test", [] { throw std::runtime_error("ours"); }), std::runtime_error);
            // a later error is still caught by its own guard
            EXPECT_THROW(detail::guarded("test", [] { mju_error("again"); }), Error);
        }

        TEST(Mujoco, WarningsGoToTheSink) {
            std::vector<std::string> got;
            set_mujoco_message_sink([&](const char* m) { got.emplace_back(m); });  // installs the handlers
            mju_warning("careful");
            set_mujoco_message_sink({});
            ASSERT_EQ(got.size(), 1U);
            EXPECT_EQ(got[0], "careful");
        }

        TEST(Mujoco, AnAllocationMuJoCoCannotMakeIsAnError) {
            // mju_malloc reports a failed allocation through mju_error; an allocator that has nothing left shows it
            mju_user_malloc = [](std::size_t) -> void* { return nullptr; };
            EXPECT_THROW(detail::guarded("test: a buffer", [] { mju_free(mju_malloc(1024)); }), Error);
            mju_user_malloc = nullptr;
        }

    }  // namespace
}  // namespace kestrel::sim
