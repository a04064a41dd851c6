// SPDX-License-Identifier: MIT
#include "kestrel/filter/FootDown.hpp"

#include <gtest/gtest.h>

namespace kestrel::filter {
    namespace {

        Eigen::Isometry3d sole(double x, double y, double z) {
            Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
            H.translation()     = Eigen::Vector3d(x, y, z);
            return H;
        }

        TEST(FootDown, LoadHysteresisAndDwell) {
            FootDownDetector d;
            const auto l    = sole(0, 0.1, -0.44);
            const auto r    = sole(0, -0.1, -0.44);
            const double dt = 0.01;
            d.update(dt, std::array<double, 2>{30.0, 30.0}, l, r);
            EXPECT_EQ(d.phase(), PlantedPhase::DOUBLE);
            // the right foot unloads: it lifts once below load_up and the dwell time has passed
            d.update(dt, std::array<double, 2>{60.0, 8.0}, l, r);  // in the band: unchanged
            EXPECT_TRUE(d.right_down());
            d.update(dt, std::array<double, 2>{60.0, 1.0}, l, r);
            EXPECT_FALSE(d.right_down());
            EXPECT_EQ(d.phase(), PlantedPhase::LEFT);
            // a contact spike shorter than the dwell time does not set it down
            d.update(0.005, std::array<double, 2>{60.0, 20.0}, l, r);
            EXPECT_FALSE(d.right_down());
            d.update(0.005, std::array<double, 2>{60.0, 2.0}, l, r);
            d.update(0.01, std::array<double, 2>{60.0, 9.0}, l, r);  // band: still up
            EXPECT_FALSE(d.right_down());
            d.update(0.01, std::array<double, 2>{40.0, 25.0}, l, r);
            d.update(0.01, std::array<double, 2>{40.0, 25.0}, l, r);
            EXPECT_EQ(d.phase(), PlantedPhase::DOUBLE);
        }

        TEST(FootDown, KinematicFallbackFindsTheLiftedFoot) {
            FootDownDetector d;
            const double dt = 0.01;
            for (int i = 0; i < 5; ++i) {
                d.update(dt, std::nullopt, sole(0, 0.1, -0.44), sole(0, -0.1, -0.41));
            }
            EXPECT_EQ(d.phase(), PlantedPhase::LEFT);
            for (int i = 0; i < 5; ++i) {
                d.update(dt, std::nullopt, sole(0, 0.1, -0.42), sole(0, -0.1, -0.44));
            }
            EXPECT_EQ(d.phase(), PlantedPhase::RIGHT);
            // inside the hysteresis band (7 mm with threshold 10 mm, release below 6 mm): unchanged
            for (int i = 0; i < 5; ++i) {
                d.update(dt, std::nullopt, sole(0, 0.1, -0.433), sole(0, -0.1, -0.44));
            }
            EXPECT_EQ(d.phase(), PlantedPhase::RIGHT);
            for (int i = 0; i < 5; ++i) {
                d.update(dt, std::nullopt, sole(0, 0.1, -0.438), sole(0, -0.1, -0.44));
            }
            EXPECT_EQ(d.phase(), PlantedPhase::DOUBLE);
        }

        TEST(FootDown, NeitherFootLoadedIsNotASingleSupport) {
            FootDownDetector d;
            for (int i = 0; i < 5; ++i) {
                d.update(0.01, std::array<double, 2>{0.0, 0.0}, sole(0, 0.1, -0.4), sole(0, -0.1, -0.4));
            }
            EXPECT_FALSE(d.left_down());
            EXPECT_FALSE(d.right_down());
            EXPECT_EQ(d.phase(), PlantedPhase::DOUBLE);
        }

    }  // namespace
}  // namespace kestrel::filter
