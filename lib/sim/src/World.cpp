// SPDX-License-Identifier: MIT
#include "kestrel/sim/World.hpp"

#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <random>
#include <sstream>

#include <mujoco/mujoco.h>

#include "Convention.hpp"
#include "Mujoco.hpp"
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

        /// what makes one robot differ from the nominal one, drawn once from the seed
        struct Robot {
            Eigen::Vector3d accelerometer_bias = Eigen::Vector3d::Zero();  ///< m/s^2
            Eigen::Vector3d gyroscope_bias     = Eigen::Vector3d::Zero();  ///< rad/s
            std::array<double, 8> touch_scale{1, 1, 1, 1, 1, 1, 1, 1};
            std::vector<double> servo_strength;  ///< (servos) factor on kp, kd and the torque limit
            std::vector<double> encoder;         ///< (servos) rad, the last reading through the gear play; NaN: none
        };
        std::vector<Robot> robots;

        /// the whole world's state at one physics step, for readings that arrive late
        struct Snapshot {
            double time = -1.0;  ///< s; < 0 = empty
            std::vector<double> qpos, qvel, sensordata;
        };
        std::vector<Snapshot> history;  ///< ring buffer, `next` is the oldest
        std::size_t next = 0;

        /// a servo target on its way down the bus
        struct Command {
            double time = 0.0;  ///< s, when it reaches the servo
            int robot   = 0;
            int servo   = 0;
            ServoTarget target;
        };
        std::deque<Command> commands;  ///< in order of time

        /// a push in progress (World::push)
        struct Push {
            int robot               = 0;
            Eigen::Vector3d force_f = Eigen::Vector3d::Zero();  ///< N, field frame, at the torso origin
            long steps_left         = 0;
        };
        std::vector<Push> pushes;

        void forget_history() {
            for (auto& h : history) {
                h.time = -1.0;
            }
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
            H.translation()     = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * static_cast<std::ptrdiff_t>(body));
            H.linear()          = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
                d->xmat + 9 * static_cast<std::ptrdiff_t>(body));
            return H;
        }

    }  // namespace

    World::World(WorldDescription description)
        : description_(std::move(description)), field_(description_.field), noise_(std::make_unique<Noise>()) {
        detail::install_mujoco_handlers();
        try {
            build();
        } catch (const std::bad_alloc&) {
            release();
            throw Error("world: out of memory building the simulated world (" +
                        std::to_string(description_.robots.size()) + " robots of " +
                        std::to_string(description_.robot.model ? description_.robot.model->n_links() : 0) +
                        " links on a " + std::to_string(description_.field.length) + " x " +
                        std::to_string(description_.field.width) + " m field)");
        } catch (...) {
            release();
            throw;
        }
    }

    void World::release() {
        if (data_ != nullptr) {
            mj_deleteData(data_);
            data_ = nullptr;
        }
        if (model_ != nullptr) {
            mj_deleteModel(model_);
            model_ = nullptr;
        }
    }

    void World::build() {
        mjcf_ = build_mjcf(description_);

        // compile from memory: the MJCF and the generated field texture live in a virtual file system
        const auto texture = field_texture(field_);
        auto vfs           = std::make_unique<mjVFS>();
        mj_defaultVFS(vfs.get());
        add_vfs_file(vfs.get(), "world.xml", mjcf_.data(), mjcf_.size());
        add_vfs_file(vfs.get(), FIELD_TEXTURE_FILE, texture.data(), texture.size());
        char error[1024] = {0};
        mjVFS* v         = vfs.get();
        detail::guarded("world: compiling the generated world",
                        [&] { model_ = mj_loadXML("world.xml", v, error, sizeof(error)); });
        mj_deleteVFS(vfs.get());
        if (model_ == nullptr) {
            throw Error(std::string("MuJoCo could not compile the generated world: ") + error);
        }
        detail::guarded("world: allocating the simulation data", [&] { data_ = mj_makeData(model_); });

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
        draw_variations();
        reset();
        check_placements();
    }

    void World::draw_variations() {
        // one stream for the robots themselves, apart from the noise stream, so reset() keeps the same robots
        const auto& n = description_.noise;
        std::mt19937_64 rng(description_.seed ^ 0x9e3779b97f4a7c15ULL);
        auto factor = [&rng](double variation) {
            return variation > 0.0 ? 1.0 + std::uniform_real_distribution<double>(-variation, variation)(rng) : 1.0;
        };
        auto gaussian = [&rng](double sigma) {
            return sigma > 0.0 ? std::normal_distribution<double>(0.0, sigma)(rng) : 0.0;
        };
        for (std::size_t i = 0; i < robots_.size(); ++i) {
            const RobotIndex& r = robots_[i];
            Noise::Robot v;
            for (int a = 0; a < 3; ++a) {
                v.accelerometer_bias[a] = gaussian(n.accelerometer_bias);
                v.gyroscope_bias[a]     = gaussian(n.gyroscope_bias);
            }
            for (double& scale : v.touch_scale) {
                scale = std::max(0.0, 1.0 + gaussian(n.foot_touch_scale));
            }
            // every link of this robot: mass and inertia together, so the link keeps its shape
            for (int b = 0; b < model_->nbody; ++b) {
                if (model_->body_rootid[b] == r.root_body) {
                    const double f = factor(n.mass_variation);
                    model_->body_mass[b] *= f;
                    for (int k = 0; k < 3; ++k) {
                        model_->body_inertia[3 * b + k] *= f;
                    }
                }
            }
            // one sliding friction factor for the robot's geoms (its soles on this turf)
            const double friction = factor(n.friction_variation);
            for (int g = 0; g < model_->ngeom; ++g) {
                if (model_->body_rootid[model_->geom_bodyid[g]] == r.root_body) {
                    model_->geom_friction[3 * static_cast<std::ptrdiff_t>(g)] *= friction;
                }
            }
            // each servo's strength: gains in apply_servo, the torque limit here
            for (const int a : r.actuator) {
                const double f = factor(n.servo_variation);
                v.servo_strength.push_back(f);
                model_->actuator_forcerange[2 * static_cast<std::ptrdiff_t>(a)] *= f;
                model_->actuator_forcerange[2 * a + 1] *= f;
            }
            v.encoder.assign(r.qpos.size(), std::numeric_limits<double>::quiet_NaN());
            noise_->robots.push_back(std::move(v));
        }
        // masses changed: MuJoCo's derived constants (subtree masses, inverse weights) follow
        detail::guarded("world: the robots' mass variation", [&] { mj_setConst(model_, data_); });

        // a ring of whole-world states long enough for the sensor latency
        if (n.sensor_latency > 0.0) {
            const auto steps = static_cast<std::size_t>(std::ceil(n.sensor_latency / description_.timestep - 1e-9));
            noise_->history.resize(steps + 2);
            for (auto& h : noise_->history) {
                h.qpos.resize(static_cast<std::size_t>(model_->nq));
                h.qvel.resize(static_cast<std::size_t>(model_->nv));
                h.sensordata.resize(static_cast<std::size_t>(model_->nsensordata));
            }
        }
    }

    World::~World() {
        release();
    }

    mjData_* World::data() const {
        return data_;
    }

    int World::robot_count() const {
        return static_cast<int>(robots_.size());
    }

    void World::sync() const {
        if (dirty_) {
            detail::guarded("world: computing the current state", [this] { mj_forward(model_, data_); });
            dirty_ = false;
        }
    }

    double World::time() const {
        return data_->time;
    }

    void World::step(int steps) {
        if (!failure_.empty()) {
            throw Error(failure_ + " (reset() the world to go on)");
        }
        if (!placements_checked_) {
            check_placements();
        }
        auto& history = noise_->history;
        for (int i = 0; i < steps; ++i) {
            // servo targets whose bus delay has passed reach the servos
            auto& commands = noise_->commands;
            while (!commands.empty() && commands.front().time <= data_->time + 1e-9) {
                const Noise::Command& c = commands.front();
                apply_servo(c.robot, c.servo, c.target);
                commands.pop_front();
            }
            // keep this step's state for late readings: positions before the step, and the sensors the step
            // computes from them
            Noise::Snapshot* h = nullptr;
            if (!history.empty()) {
                h            = &history[noise_->next];
                noise_->next = (noise_->next + 1) % history.size();
                h->time      = data_->time;
                std::copy_n(data_->qpos, model_->nq, h->qpos.begin());
                std::copy_n(data_->qvel, model_->nv, h->qvel.begin());
            }
            const double before = data_->time;
            bool ok             = true;
            if (noise_->pushes.empty()) {
                ok = step_guarded(0);
            } else {
                // the push's torque about the torso's centre of mass needs this step's body positions: the
                // split step (equal to mj_step for the Euler integrator) computes them first
                ok = step_guarded(1);
                if (ok) {
                    apply_pushes();
                    ok = step_guarded(2);
                }
                if (noise_->pushes.empty()) {
                    // the last push is over: no force is left behind for the next step
                    mju_zero(data_->xfrc_applied, 6 * model_->nbody);
                }
            }
            if (!ok) {
                fail("MuJoCo error in the step from t = " + std::to_string(before) +
                     " s: " + detail::last_mujoco_error());
            }
            check_warnings(before, false);
            if (h != nullptr) {
                std::copy_n(data_->sensordata, model_->nsensordata, h->sensordata.begin());
            }
        }
        dirty_ = true;
    }

    bool World::step_guarded(int part) {
        // no C++ object lives across these calls (a MuJoCo error longjmps out of them)
        struct Call {
            const mjModel* m;
            mjData* d;
            int part;
        } call{model_, data_, part};
        return detail::run_guarded(
            [](void* a) {
                const auto* c = static_cast<const Call*>(a);
                if (c->part == 0) {
                    mj_step(c->m, c->d);
                } else if (c->part == 1) {
                    mj_step1(c->m, c->d);
                } else {
                    mj_step2(c->m, c->d);
                }
            },
            &call);
    }

    void World::fail(const std::string& what) {
        // MuJoCo may have reset the state already: nothing after this is the simulation that was asked for
        failure_ = what;
        dirty_   = true;
        throw Error(what);
    }

    std::string World::describe_index(int warning, int info) const {
        // what the warning's index is: a position coordinate, a degree of freedom or an actuator
        int joint = -1;
        std::string what;
        if (warning == mjWARN_BADQPOS && info >= 0 && info < model_->nq) {
            for (int j = 0; j < model_->njnt; ++j) {
                if (model_->jnt_qposadr[j] <= info) {
                    joint = j;
                }
            }
            what = "position coordinate " + std::to_string(info);
        } else if ((warning == mjWARN_BADQVEL || warning == mjWARN_BADQACC || warning == mjWARN_INERTIA) && info >= 0 &&
                   info < model_->nv) {
            joint = model_->dof_jntid[info];
            what  = "degree of freedom " + std::to_string(info);
        } else if (warning == mjWARN_BADCTRL && info >= 0 && info < model_->nu) {
            const char* n = mj_id2name(model_, mjOBJ_ACTUATOR, info);
            joint         = model_->actuator_trnid[2 * static_cast<std::ptrdiff_t>(info)];
            what          = std::string("actuator '") + (n == nullptr ? "?" : n) + "'";
        } else {
            return "";
        }
        if (joint >= 0) {
            const char* n  = mj_id2name(model_, mjOBJ_JOINT, joint);
            const int body = model_->jnt_bodyid[joint];
            const char* b  = mj_id2name(model_, mjOBJ_BODY, body);
            what +=
                std::string(", joint '") + (n == nullptr ? "?" : n) + "' of body '" + (b == nullptr ? "?" : b) + "'";
            what += ", " + owner_of_body(body);
        }
        return what;
    }

    std::string World::owner_of_body(int body) const {
        const int root = model_->body_rootid[body];
        for (std::size_t r = 0; r < robots_.size(); ++r) {
            if (robots_[r].root_body == root) {
                return "robot " + std::to_string(r) + " ('" + description_.robots[r].prefix + "')";
            }
        }
        const char* n = mj_id2name(model_, mjOBJ_BODY, root);
        return n != nullptr && std::string(n) == "ball" ? std::string("the ball") : std::string("the field");
    }

    void World::check_warnings(double before, bool first) {
        // MuJoCo counts each warning; a bad number in the state makes mj_step reset the whole world (time too)
        // and go on from there, which is never what was simulated
        for (int w = 0; w < mjNWARNING; ++w) {
            if (w == mjWARN_VGEOMFULL) {
                continue;  // the renderer's scene, not the physics
            }
            if (data_->warning[w].number > 0) {
                const int info          = data_->warning[w].lastinfo;
                static const char* id[] = {"mjWARN_INERTIA",
                                           "mjWARN_CONTACTFULL",
                                           "mjWARN_CNSTRFULL",
                                           "mjWARN_VGEOMFULL",
                                           "mjWARN_BADQPOS",
                                           "mjWARN_BADQVEL",
                                           "mjWARN_BADQACC",
                                           "mjWARN_BADCTRL"};
                const std::string where = describe_index(w, info);
                const std::string when =
                    first ? std::string("the world is unstable as placed, before stepping")
                          : "simulation unstable in the step from t = " + std::to_string(before) + " s";
                fail(when + ": " + id[w] + " (" + mju_warningText(w, info) + ")" +
                     (where.empty() ? "" : " at " + where) + "; MuJoCo resets the world, the run cannot go on");
            }
        }
        if (data_->time < before) {
            fail("simulation reset itself in the step from t = " + std::to_string(before) + " s (time went back to " +
                 std::to_string(data_->time) + " s)");
        }
    }

    void World::push(int robot, const Eigen::Vector3d& force_f, double duration) {
        if (robot < 0 || robot >= robot_count()) {
            throw Error("push: no robot " + std::to_string(robot) + " (the world has " + std::to_string(robot_count()) +
                        ")");
        }
        if (!force_f.allFinite() || force_f.norm() > MAX_PUSH_FORCE) {
            std::ostringstream os;
            os << "push: force (" << force_f.x() << ", " << force_f.y() << ", " << force_f.z() << ") N on robot "
               << robot << " must be finite and at most " << MAX_PUSH_FORCE << " N";
            throw Error(os.str());
        }
        if (!std::isfinite(duration) || duration < 0.0 || duration > MAX_PUSH_DURATION) {
            std::ostringstream os;
            os << "push: duration " << duration << " s on robot " << robot << " must be in [0, " << MAX_PUSH_DURATION
               << "] s";
            throw Error(os.str());
        }
        const auto steps = std::lround(duration / description_.timestep);
        if (steps > 0 && force_f != Eigen::Vector3d::Zero()) {
            noise_->pushes.push_back({robot, force_f, steps});
        }
    }

    void World::apply_pushes() {
        // xfrc_applied acts at a body's centre of mass: a force at the torso origin adds the torque of its arm
        mju_zero(data_->xfrc_applied, 6 * model_->nbody);
        for (auto& p : noise_->pushes) {
            const int b = robots_[static_cast<std::size_t>(p.robot)].root_body;
            const Eigen::Vector3d r =
                Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * static_cast<std::ptrdiff_t>(b)) -
                Eigen::Map<const Eigen::Vector3d>(data_->xipos + 3 * static_cast<std::ptrdiff_t>(b));
            Eigen::Map<Eigen::Vector3d> force(data_->xfrc_applied + 6 * static_cast<std::ptrdiff_t>(b));
            Eigen::Map<Eigen::Vector3d> torque(data_->xfrc_applied + 6 * static_cast<std::ptrdiff_t>(b) + 3);
            force += p.force_f;
            torque += r.cross(p.force_f);
            --p.steps_left;
        }
        std::erase_if(noise_->pushes, [](const Noise::Push& p) { return p.steps_left <= 0; });
    }

    void World::set_servo(int robot, int servo, const ServoTarget& target) {
        // out_of_range for a robot or servo the world does not have, before anything is queued
        static_cast<void>(robots_.at(static_cast<std::size_t>(robot)).actuator.at(static_cast<std::size_t>(servo)));
        if (!std::isfinite(target.position) || !std::isfinite(target.gain)) {
            std::ostringstream os;
            os << "set_servo: robot " << robot << " servo "
               << description_.robot.servos[static_cast<std::size_t>(servo)].name << ": target position "
               << target.position << " rad and gain " << target.gain << " must be finite";
            throw Error(os.str());
        }
        ServoTarget t = target;
        t.position += noise_->gaussian(description_.noise.servo_target);
        // the command travels down the bus first
        if (description_.noise.control_latency > 0.0) {
            noise_->commands.push_back({data_->time + description_.noise.control_latency, robot, servo, t});
            return;
        }
        apply_servo(robot, servo, t);
    }

    void World::apply_servo(int robot, int servo, const ServoTarget& target) {
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        const auto& p = description_.robot.servos.at(static_cast<std::size_t>(servo)).parameters;
        const int a   = r.actuator[static_cast<std::size_t>(servo)];
        const double strength =
            noise_->robots[static_cast<std::size_t>(robot)].servo_strength[static_cast<std::size_t>(servo)];
        // gain scales the PD; torque off zeroes it so only passive damping and friction act
        const double gain = target.torque_enabled ? std::clamp(target.gain, 0.0, 1.0) * strength : 0.0;
        model_->actuator_gainprm[static_cast<std::ptrdiff_t>(a) * mjNGAIN] = gain * p.kp;
        model_->actuator_biasprm[a * mjNBIAS + 1]                          = -gain * p.kp;
        model_->actuator_biasprm[a * mjNBIAS + 2]                          = -gain * p.kd;
        data_->ctrl[a]                                                     = target.position;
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
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        const auto& n = description_.noise;
        auto& v       = noise_->robots[static_cast<std::size_t>(robot)];

        // the state the reading describes: sensor_latency ago when the world has stepped that long since the last
        // teleport, else now
        const double* qpos   = data_->qpos;
        const double* qvel   = data_->qvel;
        const double* sensor = data_->sensordata;
        if (!noise_->history.empty()) {
            const double wanted             = data_->time - n.sensor_latency + 1e-9;
            const Noise::Snapshot* snapshot = nullptr;
            for (const auto& h : noise_->history) {
                if (h.time >= 0.0 && h.time <= wanted && (snapshot == nullptr || h.time > snapshot->time)) {
                    snapshot = &h;
                }
            }
            if (snapshot != nullptr) {
                qpos   = snapshot->qpos.data();
                qvel   = snapshot->qvel.data();
                sensor = snapshot->sensordata.data();
            }
        }
        // the current state's sensors need derived quantities brought up to date (a late reading was recorded
        // with them)
        if (sensor == data_->sensordata) {
            sync();
        }

        RawSensors s;
        s.time = data_->time;
        for (int i = 0; i < 3; ++i) {
            s.accelerometer[i] = sensor[r.accel_adr + i] + v.accelerometer_bias[i] + noise_->gaussian(n.accelerometer);
            s.gyroscope[i]     = sensor[r.gyro_adr + i] + v.gyroscope_bias[i] + noise_->gaussian(n.gyroscope);
        }
        // encoders: the gear play's dead band, white noise, then whole steps of the resolution
        const double resolution = description_.robot.encoder_resolution;
        const double play       = 0.5 * n.joint_backlash;
        for (std::size_t j = 0; j < r.qpos.size(); ++j) {
            const double q       = qpos[r.qpos[j]];
            double& seen         = v.encoder[j];
            seen                 = std::isnan(seen) ? q : std::clamp(seen, q - play, q + play);
            const double reading = seen + noise_->gaussian(n.joint_position);
            s.joint_position.push_back(resolution > 0.0 ? std::round(reading / resolution) * resolution : reading);
            s.joint_velocity.push_back(qvel[r.dof[j]] + noise_->gaussian(n.joint_velocity));
        }
        // load cells: a gain error each, white noise, never below zero
        for (std::size_t t = 0; t < 8; ++t) {
            s.foot_touch[t] = std::max(0.0, sensor[r.touch_adr[t]] * v.touch_scale[t] + noise_->gaussian(n.foot_touch));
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
        H.translation()     = Eigen::Map<const Eigen::Vector3d>(data_->cam_xpos + 3 * static_cast<std::ptrdiff_t>(cam));
        const Eigen::Matrix3d Rfm = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
            data_->cam_xmat + 9 * static_cast<std::ptrdiff_t>(cam));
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

    void World::check_robot_placement(int robot, const Eigen::Vector3d& rTFf, std::span<const double> joints) const {
        if (robot < 0 || robot >= robot_count()) {
            throw Error("place_robot: no robot " + std::to_string(robot) + " (the world has " +
                        std::to_string(robot_count()) + ")");
        }
        const std::string who = "place_robot: robot " + std::to_string(robot) + " ('" +
                                description_.robots[static_cast<std::size_t>(robot)].prefix + "')";
        const auto& servos = description_.robot.servos;
        if (!joints.empty() && joints.size() != servos.size()) {
            throw Error(who + ": expected " + std::to_string(servos.size()) + " joint angles, got " +
                        std::to_string(joints.size()));
        }
        const Eigen::Vector2d half = field_.ground_half_extents();
        if (!rTFf.allFinite() || std::abs(rTFf.x()) > half.x() || std::abs(rTFf.y()) > half.y() ||
            std::abs(rTFf.z()) > MAX_HEIGHT) {
            std::ostringstream os;
            os << who << ": torso position (" << rTFf.x() << ", " << rTFf.y() << ", " << rTFf.z()
               << ") m must be on the ground (|x| <= " << half.x() << ", |y| <= " << half.y()
               << " m, |z| <= " << MAX_HEIGHT << " m)";
            throw Error(os.str());
        }
        for (std::size_t j = 0; j < joints.size(); ++j) {
            // an angle far outside the joint's range is a violated limit the solver snaps back on the first step;
            // a little outside is what a fall leaves (MuJoCo's limits are soft), and a pose copied from it
            const auto& s    = servos[j];
            const bool range = s.lower < s.upper;
            if (!std::isfinite(joints[j]) || (range && (joints[j] < s.lower - MAX_JOINT_RANGE_EXCESS ||
                                                        joints[j] > s.upper + MAX_JOINT_RANGE_EXCESS))) {
                std::ostringstream os;
                os << who << ": joint " << s.name << " angle " << joints[j] << " rad";
                if (std::isfinite(joints[j])) {
                    os << " is outside its range [" << s.lower << ", " << s.upper << "] rad by more than "
                       << MAX_JOINT_RANGE_EXCESS << " rad";
                } else {
                    os << " is not finite";
                }
                throw Error(os.str());
            }
        }
    }

    void World::apply_placement(int robot, const Eigen::Isometry3d& Hft, std::span<const double> joints) {
        check_robot_placement(robot, Hft.translation(), joints);
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        if (!Hft.linear().allFinite() ||
            !(Hft.linear().transpose() * Hft.linear()).isApprox(Eigen::Matrix3d::Identity(), 1e-6)) {
            throw Error("place_robot: robot " + std::to_string(robot) + "'s torso orientation is not a rotation");
        }
        // a teleport is no motion: no late reading or command in flight describes the new state
        noise_->forget_history();
        std::erase_if(noise_->commands, [robot](const Noise::Command& c) { return c.robot == robot; });
        auto& encoder = noise_->robots[static_cast<std::size_t>(robot)].encoder;
        std::fill(encoder.begin(), encoder.end(), std::numeric_limits<double>::quiet_NaN());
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
        dirty_              = true;
        placements_checked_ = false;
    }

    void World::level_on_ground(int robot, const Eigen::Vector2d& rTFf) {
        // turn the torso so the mean sole normal points up, then lower it until the lowest sole corner touches
        const auto& r = robots_.at(static_cast<std::size_t>(robot));
        kinematics();
        const auto soles        = std::array{body_pose(data_, r.sole_body[0]), body_pose(data_, r.sole_body[1])};
        const Eigen::Vector3d z = (soles[0].linear().col(2) + soles[1].linear().col(2)).normalized();
        const Eigen::Matrix3d level =
            Eigen::Quaterniond::FromTwoVectors(z, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        Eigen::Isometry3d Hft      = body_pose(data_, r.root_body);
        Hft.linear()               = level * Hft.linear();
        std::vector<double> joints = joint_positions(robot);
        apply_placement(robot, Hft, joints);
        kinematics();
        double lowest = 1e9;
        for (const int site : r.touch_site) {
            lowest = std::min(lowest, data_->site_xpos[3 * site + 2]);
        }
        Hft.translation() = Eigen::Vector3d(rTFf.x(), rTFf.y(), Hft.translation().z() - lowest);
        apply_placement(robot, Hft, joints);
    }

    void World::place_robot(int robot, const Eigen::Vector3d& pose, std::span<const double> joints) {
        check_robot_placement(robot, Eigen::Vector3d(pose.x(), pose.y(), 0.0), joints);
        if (!std::isfinite(pose.z())) {
            throw Error("place_robot: robot " + std::to_string(robot) + "'s yaw is not finite");
        }
        Eigen::Isometry3d Hft = Eigen::Isometry3d::Identity();
        Hft.linear()          = Eigen::AngleAxisd(pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        Hft.translation()     = Eigen::Vector3d(pose.x(), pose.y(), 1.0);
        apply_placement(robot, Hft, joints);
        level_on_ground(robot, pose.head<2>());
        // hold the pose it was placed in, from now on (a placement is not a command down the bus)
        const std::size_t servos = robots_[static_cast<std::size_t>(robot)].qpos.size();
        for (std::size_t j = 0; j < servos; ++j) {
            apply_servo(robot, static_cast<int>(j), ServoTarget{joints.empty() ? 0.0 : joints[j], 1.0, true});
        }
    }

    void World::place_robot(int robot, const Eigen::Isometry3d& Hft, std::span<const double> joints) {
        apply_placement(robot, Hft, joints);
    }

    void World::place_ball(const Eigen::Vector3d& rBFf, const Eigen::Vector3d& vBf) {
        const Eigen::Vector2d half = field_.ground_half_extents();
        const double r             = description_.ball.radius;
        if (!rBFf.allFinite() || std::abs(rBFf.x()) > half.x() || std::abs(rBFf.y()) > half.y() ||
            rBFf.z() < r - MAX_PLACEMENT_OVERLAP || rBFf.z() > MAX_HEIGHT) {
            std::ostringstream os;
            os << "place_ball: the ball's centre (" << rBFf.x() << ", " << rBFf.y() << ", " << rBFf.z()
               << ") m must be on the ground (|x| <= " << half.x() << ", |y| <= " << half.y()
               << " m) with z in [radius " << r << " m, " << MAX_HEIGHT << " m]";
            throw Error(os.str());
        }
        if (!vBf.allFinite() || vBf.norm() > MAX_BALL_SPEED) {
            std::ostringstream os;
            os << "place_ball: the ball's velocity (" << vBf.x() << ", " << vBf.y() << ", " << vBf.z()
               << ") m/s must be finite and at most " << MAX_BALL_SPEED << " m/s";
            throw Error(os.str());
        }
        placements_checked_ = false;
        double* qpos        = data_->qpos + ball_qpos_;
        qpos[0]             = rBFf.x();
        qpos[1]             = rBFf.y();
        qpos[2]             = rBFf.z();
        qpos[3]             = 1.0;
        qpos[4] = qpos[5] = qpos[6] = 0.0;
        for (int i = 0; i < 6; ++i) {
            data_->qvel[ball_dof_ + i] = i < 3 ? vBf[i] : 0.0;
        }
        dirty_ = true;
    }

    std::string World::describe_geom(int geom) const {
        std::ostringstream os;
        os.precision(4);
        const int body = model_->geom_bodyid[geom];
        const int root = model_->body_rootid[body];
        const char* n  = mj_id2name(model_, mjOBJ_GEOM, geom);
        if (root == 0) {
            const Eigen::Map<const Eigen::Vector3d> p(data_->geom_xpos + 3 * static_cast<std::ptrdiff_t>(geom));
            os << "the field's '" << (n == nullptr ? "?" : n) << "'";
            if (geom != floor_geom_) {
                os << " at (" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
            }
            return os.str();
        }
        const Eigen::Map<const Eigen::Vector3d> p(data_->xpos + 3 * static_cast<std::ptrdiff_t>(root));
        os << owner_of_body(body) << " at (" << p.x() << ", " << p.y() << ", " << p.z() << ") m (geom '"
           << (n == nullptr ? "?" : n) << "')";
        return os.str();
    }

    void World::check_placements() {
        // anything placed inside anything else (robots in each other, a ball or a robot in the ground or a goal
        // post) would be thrown apart by the contact solver on the first step
        // the overlaps first: deep ones also fill the contact buffer, and a full buffer names nobody
        sync();
        for (int i = 0; i < data_->ncon; ++i) {
            const mjContact& c = data_->contact[i];
            const bool floor   = c.geom1 == floor_geom_ || c.geom2 == floor_geom_;
            const double limit = floor ? MAX_FLOOR_PENETRATION : MAX_PLACEMENT_OVERLAP;
            if (c.dist < -limit) {
                std::ostringstream os;
                os.precision(3);
                os << "world placement: " << describe_geom(c.geom1) << " and " << describe_geom(c.geom2)
                   << " overlap by " << -c.dist << " m (at most " << limit << " m is allowed); place them apart";
                throw Error(os.str());
            }
        }
        check_warnings(data_->time, true);
        placements_checked_ = true;
    }

    void World::kinematics() {
        detail::guarded("world: placing a robot", [this] { mj_kinematics(model_, data_); });
    }

    void World::reset() {
        // fresh data, nominal gains, the described placements, and the noise stream from its seed
        detail::guarded("world: reset", [this] { mj_resetData(model_, data_); });
        std::memset(data_->warning, 0, sizeof(data_->warning));
        failure_.clear();
        noise_->rng.seed(description_.seed);
        noise_->commands.clear();
        noise_->pushes.clear();
        noise_->next = 0;
        for (int i = 0; i < robot_count(); ++i) {
            const auto& p = description_.robots[static_cast<std::size_t>(i)];
            place_robot(i, p.pose, p.joints);
        }
        place_ball(description_.ball_position);
        dirty_ = true;
        sync();
    }

}  // namespace kestrel::sim
