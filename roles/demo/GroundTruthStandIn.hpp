// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// STAND-IN, to be deleted when vision (ball detection) and localisation (field pose) land: it reads the ball and
/// the robot's own pose from the simulator's ground truth and publishes them as if they had been perceived. Nothing
/// outside the demo role may use these messages.

#include <memory>

#include <Eigen/Geometry>

#include "kestrel/framework/Reactor.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::demo {

    /// Where the robot believes the ball is (field frame), from ground truth.
    struct StandInBall {
        Clock::time_point time{};
        Eigen::Vector3d rBFf = Eigen::Vector3d::Zero();  ///< (m) ball centre in the field frame {f}
    };

    /// Where the robot believes it is (field frame), from ground truth.
    struct StandInSelf {
        Clock::time_point time{};
        Eigen::Isometry3d Hft = Eigen::Isometry3d::Identity();  ///< torso {t} in the field frame {f}
    };

    /// GroundTruthStandIn: consumes message::platform::GroundTruth, emits StandInBall and StandInSelf.
    class GroundTruthStandIn : public Reactor {
    public:
        explicit GroundTruthStandIn(Environment environment) : Reactor(std::move(environment)) {
            on<Trigger<message::platform::GroundTruth>>().then(
                "ground truth", [this](const message::platform::GroundTruth& g) {
                    emit(std::make_unique<StandInBall>(StandInBall{g.timestamp, g.rBFf}));
                    emit(std::make_unique<StandInSelf>(StandInSelf{g.timestamp, g.Hft}));
                });
        }
    };

}  // namespace kestrel::demo
