// SPDX-License-Identifier: MIT
#include "kestrel/filter/MahonyFilter.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {
    namespace {

        constexpr double G = 9.81;

        Eigen::Vector3d specific_force(const Eigen::Matrix3d& Rwt) {
            return Rwt.transpose() * Eigen::Vector3d(0, 0, G);
        }

        double tilt_error(const Eigen::Quaterniond& estimate, const Eigen::Matrix3d& truth) {
            // angle between estimated and true world z seen from the torso: the roll/pitch error
            const Eigen::Vector3d a = estimate.conjugate() * Eigen::Vector3d::UnitZ();
            const Eigen::Vector3d b = truth.transpose() * Eigen::Vector3d::UnitZ();
            return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
        }

        TEST(MahonyFilter, ConvergesToAStaticTiltFromTheWrongStart) {
            MahonyFilter f;  // starts at pitch 0.178
            const Eigen::Matrix3d truth = math::rpy_to_rotation({0.1, -0.2, 0.4});
            EXPECT_GT(tilt_error(f.Rwt(), truth), 0.3);
            for (int i = 0; i < 6000; ++i) {
                f.update(0.01, specific_force(truth), Eigen::Vector3d::Zero(), f.config().kp_standing);
            }
            EXPECT_LT(tilt_error(f.Rwt(), truth), 1e-3);
        }

        TEST(MahonyFilter, LearnsATiltGyroBias) {
            MahonyConfig c;
            c.initial_rpy = Eigen::Vector3d::Zero();
            MahonyFilter f(c);
            const Eigen::Vector3d bias(0.02, -0.015, 0.0);
            for (int i = 0; i < 20000; ++i) {
                f.update(0.01, specific_force(Eigen::Matrix3d::Identity()), bias, c.kp_dynamic);
            }
            EXPECT_NEAR(f.bias().x(), -bias.x(), 1e-3);
            EXPECT_NEAR(f.bias().y(), -bias.y(), 1e-3);
            EXPECT_LT(tilt_error(f.Rwt(), Eigen::Matrix3d::Identity()), 1e-3);
        }

        TEST(MahonyFilter, TracksARotationFromTheGyro) {
            MahonyConfig c;
            c.initial_rpy = Eigen::Vector3d::Zero();
            MahonyFilter f(c);
            Eigen::Matrix3d truth = Eigen::Matrix3d::Identity();
            const double dt       = 0.005;
            for (int i = 0; i < 400; ++i) {
                // a wobble about x and y, as while walking
                const double t = i * dt;
                const Eigen::Vector3d w(0.5 * std::cos(3 * t), 0.3 * std::sin(5 * t), 0.2);
                truth = truth * Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix();
                f.update(dt, specific_force(truth), w, c.kp_dynamic);
            }
            EXPECT_LT(tilt_error(f.Rwt(), truth), 2e-3);
        }

        TEST(MahonyFilter, IgnoresBadInput) {
            MahonyFilter f;
            const Eigen::Quaterniond before = f.Rwt();
            f.update(0.0, {0, 0, G}, {1, 1, 1}, 0.8);
            f.update(-0.01, {0, 0, G}, {1, 1, 1}, 0.8);
            EXPECT_TRUE(f.Rwt().isApprox(before));
            f.update(0.01, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.8);  // free fall: no correction
            EXPECT_TRUE(f.Rwt().isApprox(before));
        }

    }  // namespace
}  // namespace kestrel::filter
