// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Where the robot believes the ball and the field are (NUbots' localisation messages, reduced to what behaviour
/// reads today). Produced by localisation; until it exists, only by the demo's ground-truth stand-in.

#include <Eigen/Geometry>

#include "kestrel/framework/Clock.hpp"

namespace kestrel::message::localisation {

    /// The ball's estimated position.
    struct Ball {
        Clock::time_point time{};                        ///< when it was last measured (plant clock)
        Eigen::Vector3d rBWw = Eigen::Vector3d::Zero();  ///< (m) ball centre in the world (odometry) frame {w}
    };

    /// The field's estimated pose.
    struct Field {
        Clock::time_point time{};                               ///< plant clock
        Eigen::Isometry3d Hfw = Eigen::Isometry3d::Identity();  ///< world (odometry) frame {w} in the field frame {f}
    };

}  // namespace kestrel::message::localisation
