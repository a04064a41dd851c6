// SPDX-License-Identifier: MIT
#include "kestrel/filter/FootDown.hpp"

#include <cmath>

namespace kestrel::filter {

    void FootDownDetector::reset() {
        down_  = {true, true};
        since_ = {0.0, 0.0};
    }

    void FootDownDetector::settle(std::size_t foot, bool wanted, double dt) {
        since_[foot] += dt > 0.0 ? dt : 0.0;
        // a state change must wait out the dwell time so chatter at contact does not flip the anchor
        if (wanted != down_[foot] && since_[foot] >= config_.min_dwell) {
            down_[foot]  = wanted;
            since_[foot] = 0.0;
        }
    }

    void FootDownDetector::update(double dt,
                                  const std::optional<std::array<double, 2>>& load,
                                  const Eigen::Isometry3d& Htl,
                                  const Eigen::Isometry3d& Htr) {
        std::array<bool, 2> wanted = down_;
        if (load) {
            // touch sensors: down above load_down, up below load_up, unchanged in between
            for (std::size_t i = 0; i < 2; ++i) {
                const double f = (*load)[i];
                if (f > config_.load_down) {
                    wanted[i] = true;
                } else if (f < config_.load_up) {
                    wanted[i] = false;
                }
            }
        } else {
            // kinematics: the right sole seen from the left sole; a clearly higher foot is up
            const double z     = (Htl.inverse() * Htr).translation().z();
            const double upper = config_.height_threshold;
            const double lower = config_.height_threshold - config_.height_hysteresis;
            if (z > upper) {
                wanted = {true, false};
            } else if (z < -upper) {
                wanted = {false, true};
            } else if (std::abs(z) < lower) {
                wanted = {true, true};
            }
        }
        settle(0, wanted[0], dt);
        settle(1, wanted[1], dt);
    }

    PlantedPhase FootDownDetector::phase() const {
        if (down_[0] && down_[1]) {
            return PlantedPhase::DOUBLE;
        }
        if (down_[0]) {
            return PlantedPhase::LEFT;
        }
        if (down_[1]) {
            return PlantedPhase::RIGHT;
        }
        // neither foot loaded (in the air, or lying down): report DOUBLE so no anchor switch is triggered
        return PlantedPhase::DOUBLE;
    }

}  // namespace kestrel::filter
