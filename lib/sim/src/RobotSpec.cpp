// SPDX-License-Identifier: MIT
#include "kestrel/sim/RobotSpec.hpp"

#include <numbers>

#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {

    namespace {

        // mjlab nugus_constants.py (motion.md §1.7): PD gains, effort limit and armature per servo model; a small
        // passive damping keeps a limp joint from swinging freely
        constexpr ServoParameters MX64{31.16, 0.678, 6.16, 0.01195, 0.05, 0.0};
        constexpr ServoParameters MX106{56.05, 1.655, 11.09, 0.0266, 0.05, 0.0};
        constexpr ServoParameters XH540{56.05, 1.655, 11.09, 0.0266, 0.05, 0.0};

        struct Row {
            const char* name;
            const char* joint;
            ServoParameters parameters;
            double lower;
            double upper;
        };

        // ServoID order and joint ranges of robot/nugus/servos.yaml
        constexpr Row NUGUS[] = {
            {"R_SHOULDER_PITCH", "right_shoulder_pitch", MX64, -2.0, 3.14},
            {"L_SHOULDER_PITCH", "left_shoulder_pitch", MX64, -2.0, 3.14},
            {"R_SHOULDER_ROLL", "right_shoulder_roll", MX64, -2.0, 0.5},
            {"L_SHOULDER_ROLL", "left_shoulder_roll", MX64, -0.5, 2.0},
            {"R_ELBOW", "right_elbow_pitch", MX64, -2.8, 0.0},
            {"L_ELBOW", "left_elbow_pitch", MX64, -2.8, 0.0},
            {"R_HIP_YAW", "right_hip_yaw", MX106, -1.0, 1.0},
            {"L_HIP_YAW", "left_hip_yaw", MX106, -1.0, 1.0},
            {"R_HIP_ROLL", "right_hip_roll", XH540, -1.0, 0.5},
            {"L_HIP_ROLL", "left_hip_roll", XH540, -0.5, 1.0},
            {"R_HIP_PITCH", "right_hip_pitch", XH540, -2.4, 1.4},
            {"L_HIP_PITCH", "left_hip_pitch", XH540, -2.4, 1.4},
            {"R_KNEE", "right_knee_pitch", XH540, 0.0, 2.7},
            {"L_KNEE", "left_knee_pitch", XH540, 0.0, 2.7},
            {"R_ANKLE_PITCH", "right_ankle_pitch", XH540, -1.6, 1.0},
            {"L_ANKLE_PITCH", "left_ankle_pitch", XH540, -1.6, 1.0},
            {"R_ANKLE_ROLL", "right_ankle_roll", XH540, -0.7, 0.7},
            {"L_ANKLE_ROLL", "left_ankle_roll", XH540, -0.7, 0.7},
            {"HEAD_YAW", "neck_yaw", MX64, -std::numbers::pi / 2.0, std::numbers::pi / 2.0},
            {"HEAD_PITCH", "head_pitch", MX64, -0.6, 1.3},
        };

    }  // namespace

    RobotSpec nugus_robot(const std::filesystem::path& urdf) {
        RobotSpec spec;
        spec.urdf = load_urdf(urdf);
        for (const auto& row : NUGUS) {
            if (spec.urdf.joint(row.joint) == nullptr) {
                throw Error(urdf.string() + ": not a NUgus: servo " + row.name + " needs joint '" + row.joint +
                            "', which the file does not define");
            }
            spec.servos.push_back({row.name, row.joint, row.parameters, row.lower, row.upper});
        }
        return spec;
    }

    std::vector<double> nugus_stand_pose() {
        // shoulder pitch 1.7 and elbow -0.7 put the arms down beside the torso
        return {1.71, 1.71, -0.197, 0.197, -0.713, -0.713,  // shoulders and elbows
                0.0,  0.0,  -0.163, 0.163, -0.904, -0.904,  // hip yaw, roll, pitch
                1.20, 1.20, -0.51,  -0.51, 0.166,  -0.166,  // knee, ankle pitch, ankle roll
                0.0,  0.0};                                 // head
    }

}  // namespace kestrel::sim
