// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Motion tasks (Director tasks of the skill and actuation layers) and the walk's state.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kestrel::message::motion {

    /// Skill task: walk with a velocity command.
    struct Walk {
        Eigen::Vector3d velocity_target = Eigen::Vector3d::Zero();  ///< (m/s, m/s, rad/s) in the torso frame {t}
    };

    /// Skill task: kick the ball; the foot on the ball's side kicks.
    struct Kick {
        Eigen::Vector3d rBTt = Eigen::Vector3d(0.25, -0.14, 0.0);  ///< (m) ball centre in the torso frame {t}
    };

    /// Skill task: point the head camera at a point or along a direction.
    struct Look {
        Eigen::Vector3d target = Eigen::Vector3d::UnitX();  ///< (m) point rPTt, or a direction uPTt, in the torso frame
        bool is_point          = false;                     ///< true: target is a point; false: a direction
    };

    /// Actuation task: play a keyframe script (robot/nugus/scripts/<name>.yaml) on the body from the joints'
    /// current angles; provided by actuation/Script, Done when the script has played.
    struct PlayScript {
        std::string name;                ///< script name, the file's stem (e.g. "StandUpBack")
        double duration_modifier = 1.0;  ///< scales every frame's duration (< 1 plays faster), > 0
    };

    /// Skill task: get up from lying on the front, the back or a side; provided by skill/GetUp.
    struct GetUp {};

    /// One servo's command (a member of a BodyServos or HeadServos task; actuation/Servos turns it into a Servo<id>
    /// task).
    struct ServoCommand {
        int id           = 0;    ///< servo index (ServoID)
        double position  = 0.0;  ///< rad
        double gain      = 1.0;  ///< fraction [0, 1] of the nominal position gain
        double torque    = 1.0;  ///< fraction [0, 1]; 0 = limp
        double goal_time = 0.0;  ///< s after the command starts at which the servo arrives; 0 = at once
    };

    /// Actuation task: one servo (ID = ServoID index 0..19) moves to `position`, arriving `goal_time` after the
    /// task starts, then holds; provided by actuation/Servo, Done once the goal time has passed.
    template <int ID>
    struct Servo {
        double position  = 0.0;  ///< rad, joint angle to reach
        double gain      = 1.0;  ///< fraction [0, 1] of the nominal position gain
        double torque    = 1.0;  ///< fraction [0, 1]; 0 = limp
        double goal_time = 0.0;  ///< s after the task starts; 0 = at once
    };

    /// Actuation task: both soles at poses in the torso frame, through the leg IK; provided by actuation/LegIK.
    struct LegIK {
        Eigen::Isometry3d Htl = Eigen::Isometry3d::Identity();  ///< left sole {l} in the torso frame {t}
        Eigen::Isometry3d Htr = Eigen::Isometry3d::Identity();  ///< right sole {r} in the torso frame {t}
        double gain           = 1.0;                            ///< fraction [0, 1] of the nominal position gain
    };

    /// Actuation task: the head camera's optical axis along a direction in the torso frame, through the head IK;
    /// provided by actuation/HeadIK.
    struct HeadIK {
        Eigen::Vector3d uPCt = Eigen::Vector3d::UnitX();  ///< unit direction to look along, torso frame {t}
        double gain          = 1.0;                       ///< fraction [0, 1] of the nominal position gain
        std::optional<Eigen::Vector3d> rPTt{};            ///< (m) if set: look at this point of {t} instead
    };

    /// Actuation task: the body's servos (legs and arms, ServoID 0..17) at once; provided by actuation/Servos, which
    /// emits one Servo<id> task per command and is Done when all of them are.
    struct BodyServos {
        std::vector<ServoCommand> commands;  ///< (n) any subset of the servos
    };

    /// Actuation task: the two head servos (ServoID 18, 19); provided by actuation/Servos like BodyServos.
    struct HeadServos {
        std::vector<ServoCommand> commands;  ///< (n) HEAD_YAW and/or HEAD_PITCH
    };

    /// What the walk engine is doing (emitted by skill/Walk when it changes).
    struct WalkState {
        enum class State : std::uint8_t { UNKNOWN = 0, STARTING = 1, WALKING = 2, STOPPING = 3, STOPPED = 4 };
        State state                     = State::UNKNOWN;
        Eigen::Vector3d velocity_target = Eigen::Vector3d::Zero();  ///< (m/s, m/s, rad/s) the slew-limited command
    };

}  // namespace kestrel::message::motion
