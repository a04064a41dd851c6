// SPDX-License-Identifier: MIT
#include "kestrel/math/Rotation.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace kestrel::math {
    namespace {

        TEST(Rotation, RpyRoundTrip) {
            std::mt19937 rng(3);
            std::uniform_real_distribution<double> angle(-3.0, 3.0);
            std::uniform_real_distribution<double> pitch(-1.5, 1.5);
            for (int i = 0; i < 500; ++i) {
                const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
                EXPECT_TRUE(rotation_to_rpy(rpy_to_rotation(rpy)).isApprox(rpy, 1e-9)) << rpy.transpose();
            }
        }

        TEST(Rotation, IntrinsicZyxOrder) {
            // a pure yaw then pitch: the x axis first turns left, then tips down (positive pitch about the new y)
            const Eigen::Matrix3d R = rpy_to_rotation({0.0, std::numbers::pi / 2, std::numbers::pi / 2});
            EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
            EXPECT_TRUE((R * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
        }

        TEST(Rotation, WrapAngle) {
            EXPECT_NEAR(wrap_angle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
            EXPECT_NEAR(wrap_angle(-3 * std::numbers::pi / 2), std::numbers::pi / 2, 1e-12);
            EXPECT_NEAR(wrap_angle(std::numbers::pi), std::numbers::pi, 1e-12);
            EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
            EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
        }

        TEST(Rotation, FlattenKeepsPositionXYAndHeading) {
            const Eigen::Isometry3d H = pose_from_rpy({1.0, -2.0, 0.3}, {0.1, -0.2, 0.7});
            const Eigen::Isometry3d F = flatten_to_ground(H);
            EXPECT_TRUE(F.translation().isApprox(Eigen::Vector3d(1.0, -2.0, 0.0)));
            EXPECT_NEAR(yaw_of(F.linear()), yaw_of(H.linear()), 1e-12);
            EXPECT_TRUE((F.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ()));
        }

        TEST(Rotation, HeadingIsTheTwistAboutWorldZAndStaysDefinedLyingDown) {
            const double pi = std::numbers::pi;
            std::mt19937 rng(5);
            std::uniform_real_distribution<double> angle(-3.0, 3.0);
            std::uniform_real_distribution<double> tilt(-1.4, 1.4);
            for (int i = 0; i < 500; ++i) {
                const Eigen::Matrix3d R = rpy_to_rotation({tilt(rng), tilt(rng), angle(rng)});
                // R = Rz(h) S with S free of any twist about z: S's quaternion has no z part
                const double h          = heading_of(R);
                const Eigen::Matrix3d S = Eigen::AngleAxisd(-h, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
                EXPECT_NEAR(Eigen::Quaterniond(S).z(), 0.0, 1e-12);
                // replacing the heading keeps the tilt (where the z axis points, up to the heading turn)
                const Eigen::Matrix3d T = with_heading(R, 0.4);
                EXPECT_NEAR(heading_of(T), 0.4, 1e-9);
                EXPECT_NEAR((T * Eigen::Vector3d::UnitZ()).z(), (R * Eigen::Vector3d::UnitZ()).z(), 1e-12);
            }
            // lying on the front (pitched forward a quarter turn) or the back, facing `a`: heading a, where the z-y-x
            // yaw and the x axis projection are undefined
            for (const double a : {-2.5, 0.0, 1.0, 3.0}) {
                for (const double pitch : {pi / 2, -pi / 2}) {
                    const Eigen::Matrix3d R = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                                                  .toRotationMatrix();
                    EXPECT_NEAR(heading_of(R), a, 1e-12) << "pitch " << pitch;
                }
            }
            // upright: the same as yaw_of
            EXPECT_NEAR(heading_of(rpy_to_rotation({0, 0, 1.2})), yaw_of(rpy_to_rotation({0, 0, 1.2})), 1e-12);
            // upside down has no heading
            EXPECT_EQ(heading_of(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitX()).toRotationMatrix()), 0.0);
        }

    }  // namespace
}  // namespace kestrel::math
