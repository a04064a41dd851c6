// SPDX-License-Identifier: MIT
#include "kestrel/nugus/SimRobot.hpp"

#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/robot/RobotLoader.hpp"

namespace kestrel::nugus {

    sim::RobotSpec sim_robot() {
        return robot::load_robot(robot_files().folder);
    }

    std::vector<double> stand_pose() {
        // the mjlab stand keyframe (motion.md §7.3) with symmetric legs; arms down beside the torso
        std::vector<double> q(SERVO_COUNT, 0.0);
        auto set = [&q](ServoID id, double angle) { q[index(id)] = angle; };
        set(ServoID::R_SHOULDER_PITCH, 1.71);
        set(ServoID::L_SHOULDER_PITCH, 1.71);
        set(ServoID::R_SHOULDER_ROLL, -0.197);
        set(ServoID::L_SHOULDER_ROLL, 0.197);
        set(ServoID::R_ELBOW, -0.713);
        set(ServoID::L_ELBOW, -0.713);
        set(ServoID::R_HIP_ROLL, -0.163);
        set(ServoID::L_HIP_ROLL, 0.163);
        set(ServoID::R_HIP_PITCH, -0.904);
        set(ServoID::L_HIP_PITCH, -0.904);
        set(ServoID::R_KNEE, 1.20);
        set(ServoID::L_KNEE, 1.20);
        set(ServoID::R_ANKLE_PITCH, -0.51);
        set(ServoID::L_ANKLE_PITCH, -0.51);
        set(ServoID::R_ANKLE_ROLL, 0.166);
        set(ServoID::L_ANKLE_ROLL, -0.166);
        return q;
    }

}  // namespace kestrel::nugus
