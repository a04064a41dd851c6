// SPDX-License-Identifier: MIT
#include "kestrel/filter/FallDetector.hpp"

#include <algorithm>
#include <cmath>

namespace kestrel::filter {

    double FallDetector::tilt(const Eigen::Matrix3d& Rwt) {
        // world z of the torso z axis is cos(tilt)
        return std::acos(std::clamp(Rwt(2, 2), -1.0, 1.0));
    }

    Balance FallDetector::update(double dt, const Eigen::Matrix3d& Rwt) {
        const double angle = tilt(Rwt);
        const double rate  = (previous_tilt_ >= 0.0 && dt > 0.0) ? (angle - previous_tilt_) / dt : 0.0;
        previous_tilt_     = angle;
        upright_for_       = angle < config_.upright_angle ? upright_for_ + std::max(dt, 0.0) : 0.0;

        if (angle > config_.fallen_angle) {
            state_ = Balance::FALLEN;
        } else if (angle > config_.falling_angle && rate > config_.falling_rate && state_ != Balance::FALLEN) {
            state_ = Balance::FALLING;
        } else if (state_ != Balance::UPRIGHT && upright_for_ >= config_.recover_time) {
            // a fall ends only once the robot has been upright for a while (after a get-up, not mid-roll)
            state_ = Balance::UPRIGHT;
        }
        return state_;
    }

    Lying classify_lying(const Eigen::Matrix3d& Rwt) {
        // the third row of Rwt holds the world-z component of each torso axis
        return classify_lying_up(Rwt.row(2).transpose());
    }

    Lying classify_lying_up(const Eigen::Vector3d& up_t) {
        Eigen::Index axis = 0;
        up_t.cwiseAbs().maxCoeff(&axis);
        const bool up = up_t[axis] > 0.0;
        switch (axis) {
            case 0:
                return up ? Lying::BACK : Lying::FRONT;
            case 1:
                return up ? Lying::RIGHT_SIDE : Lying::LEFT_SIDE;
            default:
                return up ? Lying::UPRIGHT : Lying::UPSIDE_DOWN;
        }
    }

    std::string_view to_string(Lying lying) {
        switch (lying) {
            case Lying::UPRIGHT:
                return "UPRIGHT";
            case Lying::FRONT:
                return "FRONT";
            case Lying::BACK:
                return "BACK";
            case Lying::LEFT_SIDE:
                return "LEFT_SIDE";
            case Lying::RIGHT_SIDE:
                return "RIGHT_SIDE";
            case Lying::UPSIDE_DOWN:
                return "UPSIDE_DOWN";
        }
        return "?";
    }

    std::string_view to_string(Balance balance) {
        switch (balance) {
            case Balance::UPRIGHT:
                return "UPRIGHT";
            case Balance::FALLING:
                return "FALLING";
            case Balance::FALLEN:
                return "FALLEN";
        }
        return "?";
    }

}  // namespace kestrel::filter
