// SPDX-License-Identifier: MIT
#include "kestrel/walk/WalkConfig_config.hpp"

#include <gtest/gtest.h>

#include "kestrel/config/Config.hpp"

namespace kestrel::walk {
    namespace {

        TEST(WalkConfigReader, ReadsNestedKeysAndAPartialDocumentKeepsDefaults) {
            const auto doc = config::Document::partial_from_string(
                "period: 0.35\nstep:\n  height: 0.07\n  limits: [0.3, 0.1, 0.3]\ntorso:\n  pitch: 0.3\n", "Walk.yaml");
            const auto c = config::read<WalkConfig>(doc);
            EXPECT_DOUBLE_EQ(c.period, 0.35);
            EXPECT_DOUBLE_EQ(c.step.height, 0.07);
            EXPECT_EQ(c.step.limits, Eigen::Vector3d(0.3, 0.1, 0.3));
            EXPECT_DOUBLE_EQ(c.torso.pitch, 0.3);
            EXPECT_DOUBLE_EQ(c.step.width, 0.27);  // default kept
        }

        TEST(WalkConfigReader, ErrorsNameFileAndKey) {
            try {
                (void)config::read<WalkConfig>(
                    config::Document::partial_from_string("step:\n  height: 1.5\n", "Walk.yaml"));
                FAIL() << "no error";
            } catch (const config::Error& e) {
                EXPECT_NE(std::string(e.what()).find("Walk.yaml"), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find("step.height"), std::string::npos) << e.what();
            }
            EXPECT_THROW(
                (void)config::read<WalkConfig>(config::Document::partial_from_string("stepp: {}\n", "Walk.yaml")),
                config::Error);
        }

    }  // namespace
}  // namespace kestrel::walk
