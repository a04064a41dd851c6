// SPDX-License-Identifier: MIT
#include "kestrel/filter/SensorFusion.hpp"

#include <algorithm>
#include <cmath>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {

    namespace {
        constexpr double GRAVITY = 9.81;  ///< m/s^2
    }                                     // namespace

    SensorFusion::SensorFusion(const SensorFusionConfig& config)
        : config_(config),
          mahony_(config.mahony),
          yaw_(config.yaw),
          foot_down_(config.foot_down),
          fall_(config.fall),
          stability_(config.stability) {}

    void SensorFusion::reset() {
        mahony_.reset();
        foot_down_.reset();
        fall_.reset();
        stability_.reset();
        velocity_.setZero();
        started_     = false;
        disagreeing_ = 0.0;
        force_lp_.setZero();
    }

    Eigen::Isometry3d SensorFusion::Hwr() const {
        // flattened from the torso's swing-twist heading, which (unlike the heading of its x axis that
        // flatten_to_ground reads) stays defined for a torso lying on its front or back
        Eigen::Isometry3d H = Hwt();
        H.linear() = Eigen::AngleAxisd(math::heading_of(H.linear()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return math::flatten_to_ground(H);
    }

    void SensorFusion::update(const SensorFusionInput& in) {
        // roll and pitch straight from gravity on a cold start, and whenever a robot at rest disagrees grossly with
        // the estimate (it was picked up and laid down): the gain-limited correction would take seconds
        const Eigen::Vector3d& a = in.accelerometer;
        const double g           = a.norm();
        if (g > 1e-6) {
            const Eigen::Vector3d predicted_up = mahony_.Rwt().conjugate() * Eigen::Vector3d::UnitZ();
            const double disagreement          = std::acos(std::clamp(predicted_up.dot(a / g), -1.0, 1.0));
            const bool at_rest                 = in.quasi_static && std::abs(g - GRAVITY) < 1.0;
            // the held disagreement looks at the low-passed specific force (0.1 s), which contact jolts of a
            // robot lying with its servos on do not push off 1 g
            force_lp_ = started_ ? Eigen::Vector3d(force_lp_ + std::min(1.0, in.dt / 0.1) * (a - force_lp_)) : a;
            const double g_lp = force_lp_.norm();
            const bool held_apart =
                std::abs(g_lp - GRAVITY) < 1.0 &&
                std::acos(std::clamp(predicted_up.dot(force_lp_ / g_lp), -1.0, 1.0)) > config_.reseed_angle;
            disagreeing_ = held_apart ? disagreeing_ + in.dt : 0.0;
            const bool reseed =
                !started_ || (at_rest && disagreement > config_.reseed_angle) || disagreeing_ >= config_.reseed_hold;
            if (reseed) {
                disagreeing_         = 0.0;
                const double heading = started_ ? math::heading_of(mahony_.Rwt().toRotationMatrix()) : 0.0;
                const double roll    = std::atan2(a.y(), a.z());
                const double pitch   = std::atan2(-a.x(), std::hypot(a.y(), a.z()));
                mahony_.reset(
                    Eigen::Quaterniond(math::with_heading(math::rpy_to_rotation({roll, pitch, 0.0}), heading)));
            }
        }
        // attitude: trust gravity more while standing still
        const double kp = in.quasi_static ? config_.mahony.kp_standing : config_.mahony.kp_dynamic;
        mahony_.update(in.dt, in.accelerometer, in.gyroscope, kp);
        const Eigen::Matrix3d Rwt_imu = mahony_.Rwt().toRotationMatrix();
        const Balance balance         = fall_.update(in.dt, Rwt_imu);
        const bool fallen             = balance != Balance::UPRIGHT;

        foot_down_.update(in.dt, in.foot_load, in.Htl, in.Htr);
        // measured, not claimed: upright, on both feet and still for a while is standing
        stability_.update(in.dt,
                          balance,
                          FallDetector::tilt(Rwt_imu),
                          in.gyroscope.norm(),
                          foot_down_.left_down(),
                          foot_down_.right_down());

        if (!started_) {
            // first tick: anchor on the lower sole, the torso above the origin, heading zero
            const bool left              = in.Htl.translation().z() <= in.Htr.translation().z();
            const Eigen::Isometry3d& Hta = left ? in.Htl : in.Htr;
            const Eigen::Matrix3d Rwt    = math::with_heading(Rwt_imu, 0.0);
            Eigen::Isometry3d Hwa        = Eigen::Isometry3d::Identity();
            Hwa.translation()            = Rwt * Hta.translation();
            Hwa.linear()                 = Rwt * Hta.linear();
            odometry_.reset(Hwa, left);
            yaw_.reset(0.0, odometry_.kinematic_yaw(in.Htl, in.Htr));
            started_ = true;
        }

        // heading: gyro rate about world z fused with the anchor's kinematic heading; it replaces the gyro-only
        // heading of the Mahony attitude through the swing-twist split, which (unlike z-y-x Euler angles) keeps
        // the tilt of a torso lying on its front or back
        const Eigen::Vector3d world_rate = mahony_.Rwt() * in.gyroscope;
        yaw_.update(in.dt, world_rate.z(), odometry_.kinematic_yaw(in.Htl, in.Htr), fallen);
        const Eigen::Matrix3d Rwt = math::with_heading(Rwt_imu, yaw_.yaw());

        const Eigen::Vector3d before = odometry_.Hwt().translation();
        odometry_.update(foot_down_.phase(), in.Htl, in.Htr, Rwt, fallen);

        // velocity: low-passed finite difference, zero while fallen
        if (fallen || !(in.dt > 0.0)) {
            velocity_.setZero();
        } else {
            const Eigen::Vector3d raw = (odometry_.Hwt().translation() - before) / in.dt;
            for (int i = 0; i < 2; ++i) {
                const double k = std::min(1.0, in.dt / config_.velocity_time_constant[i]);
                velocity_[i]   = k * raw[i] + (1.0 - k) * velocity_[i];
            }
            velocity_.z() = raw.z();
        }
        previous_position_ = odometry_.Hwt().translation();
    }

}  // namespace kestrel::filter
