// SPDX-License-Identifier: MIT
#include "kestrel/math/Rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kestrel::math {

    Eigen::Matrix3d rpy_to_rotation(const Eigen::Vector3d& rpy) {
        return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    }

    Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R) {
        // clamp so rounding just past +-1 does not produce NaN at the pitch singularity
        const double pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
        return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
    }

    Eigen::Isometry3d pose_from_rpy(const Eigen::Vector3d& translation, const Eigen::Vector3d& rpy) {
        Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
        H.linear()          = rpy_to_rotation(rpy);
        H.translation()     = translation;
        return H;
    }

    double wrap_angle(double angle) {
        constexpr double TWO_PI = 2.0 * std::numbers::pi;
        double wrapped          = std::fmod(angle + std::numbers::pi, TWO_PI);
        if (wrapped <= 0.0) {
            wrapped += TWO_PI;
        }
        return wrapped - std::numbers::pi;
    }

    double yaw_of(const Eigen::Matrix3d& R) {
        return std::atan2(R(1, 0), R(0, 0));
    }

    double heading_of(const Eigen::Matrix3d& R) {
        // the twist about z of the quaternion q = t s is t = normalise(w, 0, 0, z)
        const Eigen::Quaterniond q(R);
        if (std::hypot(q.w(), q.z()) < 1e-9) {
            return 0.0;
        }
        return wrap_angle(2.0 * std::atan2(q.z(), q.w()));
    }

    Eigen::Matrix3d with_heading(const Eigen::Matrix3d& R, double heading) {
        return Eigen::AngleAxisd(heading - heading_of(R), Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
    }

    Eigen::Isometry3d flatten_to_ground(const Eigen::Isometry3d& H) {
        Eigen::Isometry3d flat = Eigen::Isometry3d::Identity();
        flat.linear()          = Eigen::AngleAxisd(yaw_of(H.linear()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        flat.translation()     = Eigen::Vector3d(H.translation().x(), H.translation().y(), 0.0);
        return flat;
    }

}  // namespace kestrel::math
