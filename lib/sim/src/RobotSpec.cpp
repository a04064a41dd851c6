// SPDX-License-Identifier: MIT
#include "kestrel/sim/RobotSpec.hpp"

#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/nugus/Camera.hpp"
#include "kestrel/nugus/RobotFiles.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {

    namespace {

        // mjlab nugus_constants.py (motion.md §1.7): PD gains, effort limit and armature per servo model; the
        // XH540 uses the MX-106 numbers as mjlab does. A small passive damping keeps a limp joint from swinging.
        ServoParameters simulated(nugus::ServoModel model) {
            switch (model) {
                case nugus::ServoModel::MX64:
                    return {31.16, 0.678, 6.16, 0.01195, 0.05, 0.0};
                case nugus::ServoModel::MX106:
                case nugus::ServoModel::XH540_W270:
                    return {56.05, 1.655, 11.09, 0.0266, 0.05, 0.0};
            }
            return {};
        }

    }  // namespace

    RobotSpec nugus_robot() {
        return nugus_robot(nugus::robot_files().urdf);
    }

    RobotSpec nugus_robot(const std::filesystem::path& urdf) {
        RobotSpec spec;
        // one URDF reader for the project: lib/kinematics; its errors (file, line, element) become sim errors
        try {
            spec.model = std::make_shared<const kinematics::RobotModel>(kinematics::parse_urdf_file(urdf));
        } catch (const kinematics::ModelError& e) {
            throw Error(e.what());
        }
        const kinematics::RobotModel& model = *spec.model;

        // servos in ServoID order with the joint ranges of robot/nugus/servos.yaml
        for (const auto& s : nugus::SERVO_TABLE) {
            const std::string joint(s.joint);
            if (!model.find_joint_link(joint)) {
                throw Error(urdf.string() + ": not a NUgus: servo " + std::string(s.name) + " needs joint '" + joint +
                            "', which the file does not define");
            }
            spec.servos.push_back({std::string(s.name), joint, simulated(s.model), s.lower, s.upper});
        }
        spec.encoder_resolution = nugus::ENCODER_RESOLUTION;

        // the IMU frame when the file has one (robot/nugus does), else the torso origin, which is the same place
        spec.imu_link = model.find_link("imu") ? "imu" : model.link(0).name;

        // the head camera and its default lens (robot/nugus/camera.yaml), as the visualmesh lens vision uses
        spec.camera_link = std::string(nugus::HEAD_CAMERA_FRAME);
        const auto& lens = nugus::HEAD_CAMERA_RECTILINEAR;
        spec.lens        = visualmesh::rectilinear_lens(lens.width, lens.height, lens.horizontal_fov);
        spec.lens.centre = {-lens.centre_offset_px[0], -lens.centre_offset_px[1]};  // screen axes: left, up
        spec.lens.k      = lens.k;
        return spec;
    }

    std::vector<double> nugus_stand_pose() {
        // the mjlab stand keyframe (motion.md §7.3) with symmetric legs; arms down beside the torso
        std::vector<double> q(nugus::SERVO_COUNT, 0.0);
        auto set = [&q](nugus::ServoID id, double angle) { q[nugus::index(id)] = angle; };
        using nugus::ServoID;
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

}  // namespace kestrel::sim
