// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kestrel/kinematics/RobotModel.hpp"
#include "kestrel/kinematics/SinCos.hpp"

namespace kestrel::kinematics::detail {

    /// out = R * Rot(axis k, angle) for a coordinate axis k, built from two columns of R
    inline void rotate_about_unit_axis(const Eigen::Matrix3d& R, int k, double c, double s, Eigen::Matrix3d& out) {
        const int i = (k + 1) % 3;
        const int j = (k + 2) % 3;
        out.col(k)  = R.col(k);
        out.col(i)  = c * R.col(i) + s * R.col(j);
        out.col(j)  = c * R.col(j) - s * R.col(i);
    }

    /// pose of a 1-DOF or fixed joint's child link in its parent: Rpl, rLPp
    inline void joint_transform(const Link& l, double q, Eigen::Matrix3d& Rpl, Eigen::Vector3d& rLPp) {
        rLPp = l.rJPp;
        switch (l.joint_type) {
            case JointType::REVOLUTE:
            case JointType::CONTINUOUS:
                if (l.axis_code >= 0) {
                    const double sign = l.axis_code < 3 ? 1.0 : -1.0;
                    double s = 0.0, c = 1.0;
                    sincos(q, s, c);
                    rotate_about_unit_axis(l.Rpj, l.axis_code % 3, c, sign * s, Rpl);
                } else {
                    Rpl = l.Rpj * Eigen::AngleAxisd(q, l.axis).toRotationMatrix();
                }
                break;
            case JointType::PRISMATIC:
                Rpl = l.Rpj;
                rLPp += l.Rpj * (l.axis * q);
                break;
            default:
                Rpl = l.Rpj;
                break;
        }
    }

}  // namespace kestrel::kinematics::detail
