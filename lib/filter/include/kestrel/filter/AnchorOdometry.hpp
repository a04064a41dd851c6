// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Geometry>

#include "kestrel/filter/FootDown.hpp"

namespace kestrel::filter {

    /// Anchor-point odometry (state_estimation.md 1.4): the planted sole is assumed fixed in the world; the torso
    /// position follows from it through leg kinematics and the IMU attitude, and the anchor jumps to the other
    /// foot when the planted phase changes to it (never on DOUBLE). The new anchor is flattened onto the ground
    /// (z = 0, level) so kinematic height and tilt errors cannot build up step after step.
    ///
    /// The new foot's world pose is taken while both feet were down (the DOUBLE tick where the soles were most
    /// nearly level), not at the moment single support is detected: by then the old foot has already started
    /// to move, and carrying the anchor through it would lose that motion every step (with a 1 cm foot-lift
    /// threshold, about 15 % of the distance walked).
    class AnchorOdometry {
    public:
        AnchorOdometry() = default;

        /// Starts with the given foot as anchor at the world pose Hwp (flattened).
        void reset(const Eigen::Isometry3d& Hwp, bool left_anchor);

        /// One tick: sensed phase, sole poses in the torso Htl/Htr, and the torso attitude Rwt (IMU roll and
        /// pitch with the fused yaw). `frozen` (falling/fallen) keeps the anchor and the position unchanged.
        /// Returns the torso pose in the world, Hwt.
        const Eigen::Isometry3d& update(PlantedPhase phase,
                                        const Eigen::Isometry3d& Htl,
                                        const Eigen::Isometry3d& Htr,
                                        const Eigen::Matrix3d& Rwt,
                                        bool frozen = false);

        /// Heading of the torso implied by the anchor foot and kinematics alone (rad), for YawFilter.
        [[nodiscard]] double kinematic_yaw(const Eigen::Isometry3d& Htl, const Eigen::Isometry3d& Htr) const;

        [[nodiscard]] const Eigen::Isometry3d& Hwt() const { return Hwt_; }
        /// Anchor (planted sole) in the world.
        [[nodiscard]] const Eigen::Isometry3d& Hwp() const { return Hwp_; }
        [[nodiscard]] bool left_anchor() const { return left_anchor_; }
        /// Number of anchor switches since reset.
        [[nodiscard]] long switches() const { return switches_; }

    private:
        Eigen::Isometry3d Hwp_       = Eigen::Isometry3d::Identity();
        Eigen::Isometry3d Hwt_       = Eigen::Isometry3d::Identity();
        bool left_anchor_            = true;
        long switches_               = 0;
        bool has_candidate_          = false;  ///< a DOUBLE-support snapshot of the other foot exists
        double candidate_dz_         = 0.0;    ///< m, height difference of the soles at that snapshot
        Eigen::Isometry3d candidate_ = Eigen::Isometry3d::Identity();  ///< the other foot in the world (flat)
    };

}  // namespace kestrel::filter
