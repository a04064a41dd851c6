// SPDX-License-Identifier: MIT
#include "kestrel/sim/World.hpp"

#include <cmath>
#include <cstring>
#include <random>

#include <mujoco/mujoco.h>

#include "Convention.hpp"
#include "kestrel/sim/Error.hpp"
#include "kestrel/sim/Mjcf.hpp"

namespace kestrel::sim {

    struct World::RobotIndex {
        int root_body = -1;
        int root_qpos = -1;
        int root_dof  = -1;
        int camera    = -1;
        int accel_adr = -1;
        int gyro_adr  = -1;
        std::array<int, 8> touch_adr{};
        std::array<int, 2> sole_body{};
        std::array<int, 8> touch_site{};
        std::vector<int> actuator;
        std::vector<int> qpos;
        std::vector<int> dof;
    };

    struct World::Noise {
        std::mt19937_64 rng;
        double gaussian(double sigma) {
            if (sigma <= 0.0) {
                return 0.0;
            }
            return std::normal_distribution<double>(0.0, sigma)(rng);
        }
    };

    namespace {

        int id_of(const mjModel* m, int type, const std::string& name, const char* what) {
            const int id = mj_name2id(m, type, name.c_str());
            if (id < 0) {
                throw Error(std::string("generated world has no ") + what + " '" + name + "'");
            }
            return id;
        }

        void add_vfs_file(mjVFS* vfs, const char* name, const void* bytes, std::size_t size) {
            if (mj_makeEmptyFileVFS(vfs, name, static_cast<int>(size)) != 0) {
                throw Error(std::string("MuJoCo VFS: cannot add ") + name);
            }
            const int i = mj_findFileVFS(vfs, name);
            std::memcpy(vfs->filedata[i], bytes, size);
        }

        Eigen::Isometry3d body_pose(const mjData* d, int body) {
            Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
            H.translation()     = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
            H.linear()          = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
            return H;
        }

    }  // namespace

    World::World(WorldDescription description)
        : description_(std::move(description)), field_(description_.field), noise_(std::make_unique<Noise>()) {
        mjcf_ = build_mjcf(description_);

        // compile from memory: the MJCF and the generated field texture live in a virtual file system
        const auto texture = field_texture(field_);
        auto vfs           = std::make_unique<mjVFS>();
        mj_defaultVFS(vfs.get());
        add_vfs_file(vfs.get(), "world.xml", mjcf_.data(), mjcf_.size());
        add_vfs_file(vfs.get(), FIELD_TEXTURE_FILE, texture.data(), texture.size());
        char error[1024] = {0};
        model_           = mj_loadXML("world.xml", vfs.get(), error, sizeof(error));
        mj_deleteVFS(vfs.get());
        if (model_ == nullptr) {
            throw Error(std::string("MuJoCo could not compile the generated world: ") + error);
        }
        data_ = mj_makeData(model_);

        // index every robot's joints, actuators, sensors and frames once
        const auto& spec = description_.robot;
        for (const auto& p : description_.robots) {
            RobotIndex r;
            r.root_body          = id_of(model_, mjOBJ_BODY, p.prefix + spec.model->link(0).name, "body");
            const int root_joint = id_of(model_, mjOBJ_JOINT, p.prefix + "root", "joint");
            r.root_qpos          = model_->jnt_qposadr[root_joint];
            r.root_dof           = model_->jnt_dofadr[root_joint];
            r.camera             = id_of(model_, mjOBJ_CAMERA, p.prefix + "camera", "camera");
            r.accel_adr = model_->sensor_adr[id_of(model_, mjOBJ_SENSOR, p.prefix + "accelerometer", "sensor")];
            r.gyro_adr  = model_->sensor_adr[id_of(model_, mjOBJ_SENSOR, p.prefix + "gyro", "sensor")];
            int t       = 0;
            for (const char* foot : {"left_foot_", "right_foot_"}) {
                for (const char* corner : {"fl", "fr", "bl", "br"}) {
                    const std::string name = p.prefix + foot + corner;
                    r.touch_adr[static_cast<std::size_t>(t)] =
                        model_->sensor_adr[id_of(model_, mjOBJ_SENSOR, name, "sensor")];
                    r.touch_site[static_cast<std::size_t>(t)] = id_of(model_, mjOBJ_SITE, name, "site");
                    ++t;
                }
            }
            for (int side = 0; side < 2; ++side) {
                r.sole_body[static_cast<std::size_t>(side)] =
                    id_of(model_, mjOBJ_BODY, p.prefix + spec.sole_links[static_cast<std::size_t>(side)], "body");
            }
            for (const auto& s : spec.servos) {
                r.actuator.push_back(id_of(model_, mjOBJ_ACTUATOR, p.prefix + s.name, "actuator"));
                const int j = id_of(model_, mjOBJ_JOINT, p.prefix + s.joint, "joint");
                r.qpos.push_back(model_->jnt_qposadr[j]);
                r.dof.push_back(model_->jnt_dofadr[j]);
            }
            robots_.push_back(std::move(r));
        }
        const int ball_joint = id_of(model_, mjOBJ_JOINT, "ball", "joint");
        ball_qpos_           = model_->jnt_qposadr[ball_joint];
        ball_dof_            = model_->jnt_dofadr[ball_joint];
        overview_camera_     = id_of(model_, mjOBJ_CAMERA, "overview", "camera");
        floor_geom_          = id_of(model_, mjOBJ_GEOM, "floor", "geom");

        // label of every geom: by name for the field furniture, by owning robot for the rest
        geom_labels_.assign(static_cast<std::size_t>(model_->ngeom), Label::ENVIRONMENT);
        for (int g = 0; g < model_->ngeom; ++g) {
            const char* n          = mj_id2name(model_, mjOBJ_GEOM, g);
            const std::string name = n == nullptr ? "" : n;
            auto& label            = geom_labels_[static_cast<std::size_t>(g)];
            if (g == floor_geom_) {
                label = Label::FIELD;
            } else if (name == "ball") {
                label = Label::BALL;
            } else if (name.rfind("goal_", 0) == 0) {
                label = Label::GOAL;
            }
            const int root = model_->body_rootid[model_->geom_bodyid[g]];
            for (const auto& r : robots_) {
                if (root == r.root_body) {
                    label = Label::ROBOT;
                }
            }
        }
        reset();
    }

    World::~World() {
        if (data_ != nullptr) {
            mj_deleteData(data_);
        }
        if (model_ != nullptr) {
            mj_deleteModel(model_);
        }
    }

    mjData_* World::data() const {
        return data_;
    }

    int World::robot_count() const {
        return static_cast<int>(robots_.size());
    }

    void World::sync() const {
        if (dirty_) {
            mj_forward(model_, data_);
            dirty_ = false;
        }
    }

    double World::time() const {
        return data_->time;
    }

    void World::step(int steps) {
        for (int i = 0; i < steps; ++i) {
            mj_step(model_, data_);
        }
        dirty_ = true;
    }

    void World::set_servo(int robot, int servo, const ServoTarget& target) {
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        const auto& p = description_.robot.servos.at(static_cast<std::size_t>(servo)).parameters;
        const int a   = r.actuator[static_cast<std::size_t>(servo)];
        // gain scales the PD; torque off zeroes it so only passive damping and friction act
        const double gain                         = target.torque_enabled ? std::clamp(target.gain, 0.0, 1.0) : 0.0;
        model_->actuator_gainprm[a * mjNGAIN]     = gain * p.kp;
        model_->actuator_biasprm[a * mjNBIAS + 1] = -gain * p.kp;
        model_->actuator_biasprm[a * mjNBIAS + 2] = -gain * p.kd;
        data_->ctrl[a]                            = target.position + noise_->gaussian(description_.noise.servo_target);
    }

    void World::set_servo_positions(int robot, std::span<const double> positions) {
        if (positions.size() != description_.robot.servos.size()) {
            throw Error("set_servo_positions: expected " + std::to_string(description_.robot.servos.size()) +
                        " positions, got " + std::to_string(positions.size()));
        }
        for (std::size_t s = 0; s < positions.size(); ++s) {
            set_servo(robot, static_cast<int>(s), ServoTarget{positions[s], 1.0, true});
        }
    }

    RawSensors World::read_sensors(int robot) {
        sync();
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        const auto& n = description_.noise;
        RawSensors s;
        s.time = data_->time;
        for (int i = 0; i < 3; ++i) {
            s.accelerometer[i] = data_->sensordata[r.accel_adr + i] + noise_->gaussian(n.accelerometer);
            s.gyroscope[i]     = data_->sensordata[r.gyro_adr + i] + noise_->gaussian(n.gyroscope);
        }
        // encoders count whole steps of their resolution
        const double resolution = description_.robot.encoder_resolution;
        for (std::size_t j = 0; j < r.qpos.size(); ++j) {
            const double q = data_->qpos[r.qpos[j]] + noise_->gaussian(n.joint_position);
            s.joint_position.push_back(resolution > 0.0 ? std::round(q / resolution) * resolution : q);
            s.joint_velocity.push_back(data_->qvel[r.dof[j]] + noise_->gaussian(n.joint_velocity));
        }
        for (std::size_t t = 0; t < 8; ++t) {
            s.foot_touch[t] = data_->sensordata[r.touch_adr[t]];
        }
        return s;
    }

    Eigen::Isometry3d World::Hft(int robot) const {
        sync();
        return body_pose(data_, robots_.at(static_cast<std::size_t>(robot)).root_body);
    }

    Eigen::Vector3d World::vTf(int robot) const {
        // a free joint's first three velocities are the body origin's linear velocity in the world frame
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        return Eigen::Map<const Eigen::Vector3d>(data_->qvel + r.root_dof);
    }

    Eigen::Isometry3d World::Hfc(int robot) const {
        sync();
        const int cam       = camera_id(robot);
        Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
        H.translation()     = Eigen::Map<const Eigen::Vector3d>(data_->cam_xpos + 3 * cam);
        const Eigen::Matrix3d Rfm =
            Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->cam_xmat + 9 * cam);
        H.linear() = Rfm * detail::mujoco_camera_in_c().transpose();
        return H;
    }

    std::array<Eigen::Isometry3d, 2> World::Hfs(int robot) const {
        sync();
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        return {body_pose(data_, r.sole_body[0]), body_pose(data_, r.sole_body[1])};
    }

    std::vector<double> World::joint_positions(int robot) const {
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        std::vector<double> q;
        for (const int adr : r.qpos) {
            q.push_back(data_->qpos[adr]);
        }
        return q;
    }

    Eigen::Vector3d World::rBFf() const {
        return Eigen::Map<const Eigen::Vector3d>(data_->qpos + ball_qpos_);
    }

    Eigen::Vector3d World::vBf() const {
        return Eigen::Map<const Eigen::Vector3d>(data_->qvel + ball_dof_);
    }

    std::vector<Contact> World::contacts() const {
        sync();
        std::vector<Contact> out;
        for (int i = 0; i < data_->ncon; ++i) {
            const mjContact& c = data_->contact[i];
            mjtNum force[6];
            mj_contactForce(model_, data_, i, force);
            const char* a = mj_id2name(model_, mjOBJ_GEOM, c.geom1);
            const char* b = mj_id2name(model_, mjOBJ_GEOM, c.geom2);
            out.push_back({a == nullptr ? "" : a,
                           b == nullptr ? "" : b,
                           Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]),
                           force[0]});
        }
        return out;
    }

    int World::camera_id(int robot) const {
        return robots_.at(static_cast<std::size_t>(robot)).camera;
    }

    void World::apply_placement(int robot, const Eigen::Isometry3d& Hft, std::span<const double> joints) {
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        if (!joints.empty() && joints.size() != r.qpos.size()) {
            throw Error("place_robot: expected " + std::to_string(r.qpos.size()) + " joint angles, got " +
                        std::to_string(joints.size()));
        }
        // free joint: position then quaternion (w, x, y, z); everything at rest
        const Eigen::Quaterniond q(Hft.linear());
        double* qpos = data_->qpos + r.root_qpos;
        qpos[0]      = Hft.translation().x();
        qpos[1]      = Hft.translation().y();
        qpos[2]      = Hft.translation().z();
        qpos[3]      = q.w();
        qpos[4]      = q.x();
        qpos[5]      = q.y();
        qpos[6]      = q.z();
        for (int i = 0; i < 6; ++i) {
            data_->qvel[r.root_dof + i] = 0.0;
        }
        for (std::size_t j = 0; j < r.qpos.size(); ++j) {
            data_->qpos[r.qpos[j]] = joints.empty() ? 0.0 : joints[j];
            data_->qvel[r.dof[j]]  = 0.0;
        }
        dirty_ = true;
    }

    void World::level_on_ground(int robot, const Eigen::Vector2d& rTFf) {
        // turn the torso so the mean sole normal points up, then lower it until the lowest sole corner touches
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        mj_kinematics(model_, data_);
        const auto soles        = std::array{body_pose(data_, r.sole_body[0]), body_pose(data_, r.sole_body[1])};
        const Eigen::Vector3d z = (soles[0].linear().col(2) + soles[1].linear().col(2)).normalized();
        const Eigen::Matrix3d level =
            Eigen::Quaterniond::FromTwoVectors(z, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        Eigen::Isometry3d Hft      = body_pose(data_, r.root_body);
        Hft.linear()               = level * Hft.linear();
        std::vector<double> joints = joint_positions(robot);
        apply_placement(robot, Hft, joints);
        mj_kinematics(model_, data_);
        double lowest = 1e9;
        for (const int site : r.touch_site) {
            lowest = std::min(lowest, data_->site_xpos[3 * site + 2]);
        }
        Hft.translation() = Eigen::Vector3d(rTFf.x(), rTFf.y(), Hft.translation().z() - lowest);
        apply_placement(robot, Hft, joints);
    }

    void World::place_robot(int robot, const Eigen::Vector3d& pose, std::span<const double> joints) {
        Eigen::Isometry3d Hft = Eigen::Isometry3d::Identity();
        Hft.linear()          = Eigen::AngleAxisd(pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        Hft.translation()     = Eigen::Vector3d(pose.x(), pose.y(), 1.0);
        apply_placement(robot, Hft, joints);
        level_on_ground(robot, pose.head<2>());
        // hold the pose it was placed in
        if (!joints.empty()) {
            set_servo_positions(robot, joints);
        } else {
            const std::vector<double> zero(robots_[static_cast<std::size_t>(robot)].qpos.size(), 0.0);
            set_servo_positions(robot, zero);
        }
    }

    void World::place_robot(int robot, const Eigen::Isometry3d& Hft, std::span<const double> joints) {
        apply_placement(robot, Hft, joints);
    }

    void World::place_ball(const Eigen::Vector3d& rBFf, const Eigen::Vector3d& vBf) {
        double* qpos = data_->qpos + ball_qpos_;
        qpos[0]      = rBFf.x();
        qpos[1]      = rBFf.y();
        qpos[2]      = rBFf.z();
        qpos[3]      = 1.0;
        qpos[4] = qpos[5] = qpos[6] = 0.0;
        for (int i = 0; i < 6; ++i) {
            data_->qvel[ball_dof_ + i] = i < 3 ? vBf[i] : 0.0;
        }
        dirty_ = true;
    }

    void World::reset() {
        // fresh data, nominal gains, the described placements, and the noise stream from its seed
        mj_resetData(model_, data_);
        noise_->rng.seed(description_.seed);
        for (int i = 0; i < robot_count(); ++i) {
            const auto& p = description_.robots[static_cast<std::size_t>(i)];
            place_robot(i, p.pose, p.joints);
        }
        place_ball(description_.ball_position);
        dirty_ = true;
        sync();
    }

}  // namespace kestrel::sim
