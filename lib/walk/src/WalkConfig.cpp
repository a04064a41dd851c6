// SPDX-License-Identifier: MIT
#include "kestrel/walk/WalkConfig.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kestrel::walk {

    namespace {
        void require(bool ok, const char* key, const std::string& problem) {
            if (!ok) {
                throw std::invalid_argument(std::string("walk config: ") + key + ": " + problem);
            }
        }
        std::string got(double v) {
            return "got " + std::to_string(v);
        }
    }  // namespace

    void validate(const WalkConfig& c) {
        // the generator divides by the period and places waypoints at the ratios, so these must be interior
        require(std::isfinite(c.period) && c.period > 0.0, "period", "expected > 0 s, " + got(c.period));
        require(c.step.apex_ratio > 0.0 && c.step.apex_ratio < 1.0,
                "step.apex_ratio",
                "expected in (0, 1), " + got(c.step.apex_ratio));
        require(c.torso.sway_ratio > 0.0 && c.torso.sway_ratio < 1.0,
                "torso.sway_ratio",
                "expected in (0, 1), " + got(c.torso.sway_ratio));
        require((c.step.limits.array() > 0.0).all() && c.step.limits.allFinite(),
                "step.limits",
                "expected every limit > 0");
        require(c.step.height >= 0.0 && std::isfinite(c.step.height),
                "step.height",
                "expected >= 0 m, " + got(c.step.height));
        require(
            c.step.width > 0.0 && std::isfinite(c.step.width), "step.width", "expected > 0 m, " + got(c.step.width));
        require(c.torso.height > 0.0 && std::isfinite(c.torso.height),
                "torso.height",
                "expected > 0 m, " + got(c.torso.height));
        require((c.acceleration.array() > 0.0).all() && c.acceleration.allFinite(),
                "acceleration",
                "expected every limit > 0");
    }

}  // namespace kestrel::walk
