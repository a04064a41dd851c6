// SPDX-License-Identifier: MIT
#include "kestrel/filter/AnchorOdometry.hpp"

#include <cmath>

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {

    void AnchorOdometry::reset(const Eigen::Isometry3d& Hwp, bool left_anchor) {
        Hwp_           = math::flatten_to_ground(Hwp);
        left_anchor_   = left_anchor;
        switches_      = 0;
        has_candidate_ = false;
    }

    double AnchorOdometry::kinematic_yaw(const Eigen::Isometry3d& Htl, const Eigen::Isometry3d& Htr) const {
        const Eigen::Isometry3d& Hta = left_anchor_ ? Htl : Htr;
        return math::yaw_of(Hwp_.linear() * Hta.linear().transpose());
    }

    const Eigen::Isometry3d& AnchorOdometry::update(PlantedPhase phase,
                                                    const Eigen::Isometry3d& Htl,
                                                    const Eigen::Isometry3d& Htr,
                                                    const Eigen::Matrix3d& Rwt,
                                                    bool frozen) {
        if (frozen) {
            // keep the position, follow the attitude, so a fall does not fling the estimate away
            Hwt_.linear() = Rwt;
            return Hwt_;
        }
        // the torso hangs off the anchor: rTWw = rPWw - Rwt rPTt, using the IMU attitude rather than the
        // anchor foot's kinematic tilt (a rolling stance foot would otherwise tilt the whole estimate)
        auto torso_from = [&](const Eigen::Isometry3d& Hwa, const Eigen::Isometry3d& Hta) {
            return Eigen::Vector3d(Hwa.translation() - Rwt * Hta.translation());
        };
        const Eigen::Isometry3d& Hto = left_anchor_ ? Htl : Htr;  // the anchor foot
        const Eigen::Isometry3d& Htn = left_anchor_ ? Htr : Htl;  // the other foot
        // the other foot's world pose through the current kinematics: rNWw = rTWw + Rwt rNTt, heading from the
        // anchor's heading turned by the feet's relative yaw, flattened onto the ground
        auto other_in_world = [&]() {
            Eigen::Isometry3d Hwn = Eigen::Isometry3d::Identity();
            Hwn.translation()     = torso_from(Hwp_, Hto) + Rwt * Htn.translation();
            Hwn.linear()          = Hwp_.linear() * (Hto.linear().transpose() * Htn.linear());
            return math::flatten_to_ground(Hwn);
        };
        if (phase == PlantedPhase::DOUBLE) {
            // both feet down: remember where the other foot is, at the tick where the soles are most level
            const double dz = std::abs((Hto.inverse() * Htn).translation().z());
            if (!has_candidate_ || dz <= candidate_dz_) {
                candidate_     = other_in_world();
                candidate_dz_  = dz;
                has_candidate_ = true;
            }
        } else if ((phase == PlantedPhase::LEFT) == left_anchor_) {
            // single support on the anchor: the other foot is in the air, any snapshot is stale
            has_candidate_ = false;
        } else {
            // single support on the other foot: it becomes the anchor where it was seen landing
            Hwp_           = has_candidate_ ? candidate_ : other_in_world();
            left_anchor_   = !left_anchor_;
            has_candidate_ = false;
            ++switches_;
        }
        const Eigen::Isometry3d& Hta = left_anchor_ ? Htl : Htr;
        Hwt_.translation()           = torso_from(Hwp_, Hta);
        Hwt_.linear()                = Rwt;
        return Hwt_;
    }

}  // namespace kestrel::filter
