// SPDX-License-Identifier: MIT
#include "kestrel/filter/StabilityEstimator.hpp"

#include <algorithm>

namespace kestrel::filter {

    Stance StabilityEstimator::update(
        double dt, Balance balance, double tilt, double rate, bool left_down, bool right_down) {
        // a fall overrides everything, and a stance after it has to be earned from the start
        if (balance != Balance::UPRIGHT) {
            still_for_ = 0.0;
            stance_    = balance == Balance::FALLEN ? Stance::FALLEN : Stance::FALLING;
            return stance_;
        }
        const bool still = tilt < config_.upright_angle && rate < config_.still_rate && left_down && right_down;
        still_for_       = still ? still_for_ + std::max(dt, 0.0) : 0.0;
        if (!still) {
            stance_ = Stance::DYNAMIC;
        } else {
            stance_ = still_for_ >= config_.hold_time ? Stance::STANDING : Stance::STATIC;
        }
        return stance_;
    }

    std::string_view to_string(Stance stance) {
        switch (stance) {
            case Stance::FALLEN:
                return "FALLEN";
            case Stance::FALLING:
                return "FALLING";
            case Stance::DYNAMIC:
                return "DYNAMIC";
            case Stance::STATIC:
                return "STATIC";
            case Stance::STANDING:
                return "STANDING";
        }
        return "?";
    }

}  // namespace kestrel::filter
