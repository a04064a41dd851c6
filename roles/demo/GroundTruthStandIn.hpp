// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// STAND-IN, to be deleted when vision (ball detection) and localisation (field pose) land: it reads the ball and
/// the robot's own pose from the simulator's ground truth and publishes them as the localisation messages would,
/// relative to the robot's own odometry (Sensors::Htw), so behaviour reads them exactly as it will read the real
/// estimates. Nothing outside the demo role may install it.

#include <memory>

#include <Eigen/Geometry>

#include "kestrel/framework/Reactor.hpp"
#include "kestrel/message/input.hpp"
#include "kestrel/message/localisation.hpp"
#include "kestrel/message/platform.hpp"

namespace kestrel::demo {

    /// GroundTruthStandIn: consumes message::input::Sensors (Htw) with message::platform::GroundTruth (the same
    /// tick's truth), emits message::localisation::Ball and message::localisation::Field.
    class GroundTruthStandIn : public Reactor {
    public:
        explicit GroundTruthStandIn(Environment environment) : Reactor(std::move(environment)) {
            on<Trigger<message::input::Sensors>, With<message::platform::GroundTruth>>().then(
                "ground truth",
                [this](const message::input::Sensors& sensors, const message::platform::GroundTruth& truth) {
                    // the field as seen from the odometry frame: Hfw = Hft Htw, so Hfw Htw^-1 is the true Hft
                    const Eigen::Isometry3d Hfw = truth.Hft * sensors.Htw;
                    emit(std::make_unique<message::localisation::Field>(
                        message::localisation::Field{truth.timestamp, Hfw}));
                    emit(std::make_unique<message::localisation::Ball>(
                        message::localisation::Ball{truth.timestamp, Hfw.inverse() * truth.rBFf}));
                });
        }
    };

}  // namespace kestrel::demo
