// SPDX-License-Identifier: MIT
#include "kestrel/filter/AnchorOdometry.hpp"

#include "kestrel/math/Rotation.hpp"

namespace kestrel::filter {

    void AnchorOdometry::reset(const Eigen::Isometry3d& Hwp, bool left_anchor) {
        Hwp_         = math::flatten_to_ground(Hwp);
        left_anchor_ = left_anchor;
        switches_    = 0;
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
        const bool want_left = phase == PlantedPhase::LEFT;
        if ((phase == PlantedPhase::LEFT || phase == PlantedPhase::RIGHT) && want_left != left_anchor_) {
            // carry the anchor over to the newly planted foot through the current kinematics, then flatten it
            const Eigen::Isometry3d& Hto = left_anchor_ ? Htl : Htr;
            const Eigen::Isometry3d& Htn = want_left ? Htl : Htr;
            const Eigen::Vector3d rTWw   = torso_from(Hwp_, Hto);
            Eigen::Isometry3d Hwn        = Eigen::Isometry3d::Identity();
            Hwn.translation()            = rTWw + Rwt * Htn.translation();
            // the new foot's heading: the old anchor's heading turned by the feet's relative yaw
            Hwn.linear() = Hwp_.linear() * (Hto.linear().transpose() * Htn.linear());
            Hwp_         = math::flatten_to_ground(Hwn);
            left_anchor_ = want_left;
            ++switches_;
        }
        const Eigen::Isometry3d& Hta = left_anchor_ ? Htl : Htr;
        Hwt_.translation()           = torso_from(Hwp_, Hta);
        Hwt_.linear()                = Rwt;
        return Hwt_;
    }

}  // namespace kestrel::filter
