// SPDX-License-Identifier: MIT
#include "kestrel/filter/MahonyFilter.hpp"

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {

    MahonyFilter::MahonyFilter(const MahonyConfig& config) : config_(config) {
        reset();
    }

    void MahonyFilter::reset() {
        Rwt_  = Eigen::Quaterniond(math::rpy_to_rotation(config_.initial_rpy));
        bias_ = config_.initial_bias;
    }

    void MahonyFilter::reset(const Eigen::Quaterniond& Rwt) {
        Rwt_ = Rwt.normalized();
        bias_.setZero();
    }

    void MahonyFilter::update(double dt,
                              const Eigen::Vector3d& accelerometer,
                              const Eigen::Vector3d& gyroscope,
                              double kp) {
        if (!(dt > 0.0)) {
            return;
        }
        // the error between measured and predicted "up" in the torso frame drives the correction
        Eigen::Vector3d error = Eigen::Vector3d::Zero();
        const double norm     = accelerometer.norm();
        if (norm > 1e-6 && accelerometer.allFinite()) {
            const Eigen::Vector3d measured_up  = accelerometer / norm;
            const Eigen::Vector3d predicted_up = Rwt_.conjugate() * Eigen::Vector3d::UnitZ();
            error                              = measured_up.cross(predicted_up);
        }
        // the integral term learns the gyro bias; without Ki the bias stays at zero
        if (config_.ki > 0.0) {
            bias_ += config_.ki * error * dt;
        } else {
            bias_.setZero();
        }
        // body-rate integration of q' = q (0, w) / 2, one explicit step, then renormalise
        const Eigen::Vector3d omega = gyroscope + kp * error + bias_;
        const Eigen::Quaterniond dq(1.0, 0.5 * omega.x() * dt, 0.5 * omega.y() * dt, 0.5 * omega.z() * dt);
        Rwt_ = (Rwt_ * dq).normalized();
    }

}  // namespace kestrel::filter
