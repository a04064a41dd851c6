// SPDX-License-Identifier: MIT
#include "kestrel/filter/YawFilter.hpp"

#include <algorithm>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {

    void YawFilter::reset(double yaw, double kinematic_yaw) {
        yaw_                = math::wrap_angle(yaw);
        bias_               = 0.0;
        previous_kinematic_ = kinematic_yaw;
        initialised_        = true;
    }

    void YawFilter::update(double dt, double gyro_z, double kinematic_yaw, bool gyro_only) {
        if (!initialised_) {
            reset(kinematic_yaw, kinematic_yaw);
            return;
        }
        if (!(dt > 0.0)) {
            return;
        }
        const double kinematic_step = math::wrap_angle(kinematic_yaw - previous_kinematic_);
        previous_kinematic_         = kinematic_yaw;
        const double gyro_yaw       = yaw_ + (gyro_z - bias_) * dt;
        if (gyro_only) {
            yaw_ = math::wrap_angle(gyro_yaw);
            return;
        }
        // the bias is whatever the gyro says beyond the kinematic rate, learned slowly and clamped
        bias_ = std::clamp(
            bias_ + config_.beta * ((gyro_z - bias_) - kinematic_step / dt), -config_.max_bias, config_.max_bias);
        // blend the two predictions of the new yaw
        const double kinematic_prediction = yaw_ + kinematic_step;
        yaw_ = math::wrap_angle(gyro_yaw + config_.alpha * math::wrap_angle(kinematic_prediction - gyro_yaw));
    }

}  // namespace kestrel::filter
