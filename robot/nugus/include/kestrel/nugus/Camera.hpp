// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace kestrel::nugus {

    /// Lens projection model.
    enum class Projection : std::uint8_t {
        RECTILINEAR,  ///< pinhole, r = f tan(theta)
        EQUIDISTANT,  ///< fisheye, r = f theta
    };

    /// Intrinsics of a head-camera lens (robot/nugus/camera.yaml).
    struct CameraLens {
        Projection projection;
        int width;                               ///< px
        int height;                              ///< px
        double horizontal_fov;                   ///< rad
        double focal_length_px;                  ///< px
        std::array<double, 2> centre_offset_px;  ///< px, principal point minus image centre (x right, y down)
        std::array<double, 2> k;                 ///< radial distortion terms (zero for an ideal lens)
    };

    /// URDF link of the head camera frame {c} (x optical axis, y left, z up).
    inline constexpr std::string_view HEAD_CAMERA_FRAME = "left_camera";
    /// URDF link the head camera is fixed to.
    inline constexpr std::string_view HEAD_CAMERA_PARENT = "head";
    /// Camera position in the head link frame (rCHh), m; copy of the URDF joint `left_camera`.
    inline constexpr std::array<double, 3> HEAD_CAMERA_XYZ = {-0.0648803, -0.0699522, 0.033795};
    /// Camera orientation in the head link frame, URDF fixed-axis roll-pitch-yaw, rad.
    inline constexpr std::array<double, 3> HEAD_CAMERA_RPY = {
        std::numbers::pi / 2.0, 0.0, -(std::numbers::pi / 2.0 - std::numbers::pi / 90.0)};

    /// Default lens: 640 x 480 pinhole with a 90 deg horizontal field of view (what the simulator renders).
    inline constexpr CameraLens HEAD_CAMERA_RECTILINEAR = {
        Projection::RECTILINEAR, 640, 480, std::numbers::pi / 2.0, 320.0, {0.0, 0.0}, {0.0, 0.0}};

    /// The real lens, nominal datasheet numbers (uncalibrated): 180 deg equidistant fisheye on a 1280 x 1024 sensor.
    inline constexpr CameraLens HEAD_CAMERA_FISHEYE = {
        Projection::EQUIDISTANT, 1280, 1024, std::numbers::pi, 412.5, {0.0, 0.0}, {0.0, 0.0}};

}  // namespace kestrel::nugus
