// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace kestrel::walk {

    /// Swing-foot parameters of one step.
    struct StepConfig {
        Eigen::Vector3d limits{0.5, 0.2, 0.4};  ///< largest step (x m, y m, yaw rad) per step, each > 0
        double height     = 0.085;              ///< m, swing-foot apex above the ground
        double width      = 0.27;               ///< m, lateral distance between the sole frames
        double apex_ratio = 0.4;                ///< fraction of the period at which the swing foot peaks, (0, 1)
    };

    /// Torso parameters, all in the planted foot's sole frame {p}.
    struct TorsoConfig {
        double height = 0.44;                                 ///< m, torso origin above the planted sole
        double pitch  = 0.20943951023931956;                  ///< rad (12 deg), constant forward lean
        Eigen::Vector3d position_offset{0.01, 0.0, 0.0};      ///< m, added to every torso waypoint
        Eigen::Vector3d sway_offset{0.0, 0.1, 0.0};           ///< m, torso relative to the planted foot at peak sway
        double sway_ratio = 0.5;                              ///< fraction of the period at peak sway, (0, 1)
        Eigen::Vector3d final_position_ratio{0.5, 0.5, 1.0};  ///< torso end (x, y, yaw) as a fraction of the step
        Eigen::Vector3d start_sway_offset{0.0, 0.1, 0.0};     ///< m, sway target of the STARTING step
        /// s, forward torso offset per forward step speed (m per m/s): shifts the torso over the feet as the walk
        /// speeds up (0 in the reference engine; a Kestrel addition for backward and fast walking)
        double offset_per_speed = 0.0;
        /// rad per m/s, extra torso pitch per forward step speed (0 in the reference engine)
        double pitch_per_speed = 0.0;
    };

    /// Every parameter of the quintic walk; the defaults are the reference NUgus values (motion.md 2.2).
    struct WalkConfig {
        double period = 0.32;  ///< s, duration of one step (one foot)
        StepConfig step{};
        TorsoConfig torso{};
        Eigen::Vector3d acceleration{0.2, 0.2, 0.5};  ///< command slew limit (m/s^2, m/s^2, rad/s^2)
        /// Wait for the sensed phase to leave the planted foot before switching feet (else switch on the clock).
        bool only_switch_when_planted = false;
    };

    /// Throws std::invalid_argument naming the first inconsistent parameter (e.g. a ratio outside (0, 1)).
    void validate(const WalkConfig& config);

}  // namespace kestrel::walk
