// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/field/FieldModel.hpp"
#include "kestrel/sim/WorldDescription.hpp"

struct mjModel_;
struct mjData_;

namespace kestrel::sim {

    /// What one servo is told to do. Scripts and the walk send these through the platform module.
    struct ServoTarget {
        double position     = 0.0;   ///< rad, joint angle target
        double gain         = 1.0;   ///< fraction [0, 1] of the servo model's nominal kp and kd
        bool torque_enabled = true;  ///< false: the servo applies no torque (limp)
    };

    /// One robot's raw sensor readings, of the world's current state.
    struct RawSensors {
        double time                   = 0.0;                      ///< s, simulated
        Eigen::Vector3d accelerometer = Eigen::Vector3d::Zero();  ///< (m/s^2) specific force in {t}; +g on z upright
        Eigen::Vector3d gyroscope     = Eigen::Vector3d::Zero();  ///< (rad/s) angular velocity in {t}
        std::vector<double> joint_position;  ///< rad, servo order, quantised to the encoder resolution
        std::vector<double> joint_velocity;  ///< rad/s, servo order
        /// N, normal force in each foot corner zone: left fl, fr, bl, br, then right fl, fr, bl, br
        std::array<double, 8> foot_touch{};
    };

    /// A contact between two geoms (ground truth).
    struct Contact {
        std::string geom1;  ///< MJCF geom names, e.g. "floor", "red1_left_foot_box0", "ball"
        std::string geom2;
        Eigen::Vector3d rPFf = Eigen::Vector3d::Zero();  ///< (m) contact point in the field frame
        double normal_force  = 0.0;                      ///< N
    };

    /// Per-pixel classes of a label image, the classes the vision networks learn.
    enum class Label : std::uint8_t { ENVIRONMENT = 0, FIELD = 1, LINE = 2, BALL = 3, GOAL = 4, ROBOT = 5 };

    /// The simulated world: a MuJoCo model built from a WorldDescription, stepped at a fixed timestep.
    /// The field frame {f} is MuJoCo's world frame (origin at the centre mark, x towards our own goal, z up).
    /// Deterministic: the same description (seed included) and the same calls give bitwise identical states.
    class World {
    public:
        /// Builds the MJCF, loads it from memory and places the robots (feet flat on the ground) and the ball.
        /// Throws field::InvalidField or sim::Error naming the cause (MuJoCo's compile message included).
        explicit World(WorldDescription description);
        ~World();
        World(const World&)            = delete;
        World& operator=(const World&) = delete;

        const WorldDescription& description() const { return description_; }
        const field::FieldModel& field() const { return field_; }
        /// The generated MJCF text (for debugging and tests).
        const std::string& mjcf() const { return mjcf_; }
        int robot_count() const;
        int servo_count() const { return static_cast<int>(description_.robot.servos.size()); }

        /// s, simulated time since construction or reset.
        double time() const;
        /// Advances physics by `steps` timesteps. Throws sim::Error when the placements overlap (checked before
        /// the first step after construction or a teleport), and when the simulation becomes unstable: MuJoCo
        /// raised a warning (a bad number in the positions, velocities, accelerations or controls, which makes
        /// it reset the world; a full contact or constraint buffer; a singular inertia). The error names the
        /// warning, the simulated time and the robot, joint and body MuJoCo reports; the world then refuses to
        /// step until reset().
        void step(int steps = 1);

        /// Sets one servo's target (position and gain must be finite, else sim::Error); noise
        /// (description.noise.servo_target) is added to the position, and it acts description.noise.control_latency
        /// later (at the first step at or after that time).
        void set_servo(int robot, int servo, const ServoTarget& target);
        /// Sets every servo of a robot to the positions (servo order) at full gain, torque on.
        void set_servo_positions(int robot, std::span<const double> positions);
        /// Reads the robot's sensors as a real robot would get them (description.noise): the state of
        /// sensor_latency ago, with bias, noise, gear play and quantisation. `time` is the time of the read.
        RawSensors read_sensors(int robot);

        /// Ground truth: the torso (root link) frame in the field frame.
        Eigen::Isometry3d Hft(int robot) const;
        /// Ground truth: the torso's linear velocity (m/s) in the field frame.
        Eigen::Vector3d vTf(int robot) const;
        /// Ground truth: the head camera frame {c} in the field frame.
        Eigen::Isometry3d Hfc(int robot) const;
        /// Ground truth: the sole frames (left, right) in the field frame.
        std::array<Eigen::Isometry3d, 2> Hfs(int robot) const;
        /// Ground truth: true joint angles (rad, servo order), unquantised.
        std::vector<double> joint_positions(int robot) const;
        /// Ground truth: ball centre (m) and velocity (m/s) in the field frame.
        Eigen::Vector3d rBFf() const;
        Eigen::Vector3d vBf() const;
        /// Ground truth: every active contact.
        std::vector<Contact> contacts() const;

        /// Teleports a robot: joints set, feet flat on the ground, torso at (x, y) with yaw, at rest. Throws sim::Error
        /// for a robot the world does not have, a position that is not finite or off the ground, or a joint angle
        /// that is not finite or outside the servo's range by more than MAX_JOINT_RANGE_EXCESS.
        void place_robot(int robot, const Eigen::Vector3d& pose, std::span<const double> joints);
        /// Teleports a robot's torso to an exact pose (e.g. lying on its back), joints set, at rest.
        void place_robot(int robot, const Eigen::Isometry3d& Hft, std::span<const double> joints);
        /// Teleports the ball (centre in {f}) with a velocity. Throws sim::Error for a centre that is not finite, off
        /// the ground, lower than the radius less MAX_PLACEMENT_OVERLAP or above MAX_HEIGHT, or a velocity that is not
        /// finite or above MAX_BALL_SPEED.
        void place_ball(const Eigen::Vector3d& rBFf, const Eigen::Vector3d& vBf = Eigen::Vector3d::Zero());
        /// m, the deepest two things may be placed inside each other (robots, the ball, goal posts), and the deepest
        /// anything may be placed into the floor; deeper, the first step() or the constructor throws sim::Error
        /// naming both and their positions. A robot dropped into a lying pose a few centimetres into the floor
        /// settles (the get-up scenarios do it, up to 7 cm deep); deeper, the contact solver throws it out.
        static constexpr double MAX_PLACEMENT_OVERLAP = 0.05;
        static constexpr double MAX_FLOOR_PENETRATION = 0.1;
        /// m, the highest a torso or the ball may be placed (and the deepest a torso); x and y must be on the
        /// ground (the field and its border strip, FieldModel::ground_half_extents).
        static constexpr double MAX_HEIGHT = 20.0;
        /// rad, how far outside its servo's range a placed joint angle may be (MuJoCo's joint limits are soft, so
        /// a pose taken from a simulated fall is a little outside them).
        static constexpr double MAX_JOINT_RANGE_EXCESS = 0.25;
        /// m/s, the fastest a ball may be placed.
        static constexpr double MAX_BALL_SPEED = 50.0;
        /// N, the largest push force push() accepts (about 150 times the NUgus' weight).
        static constexpr double MAX_PUSH_FORCE = 10000.0;
        /// s, the longest push push() accepts.
        static constexpr double MAX_PUSH_DURATION = 10.0;
        /// Pushes a robot: the force `force_f` (N, in the field frame) acts at the torso (root link) origin for
        /// `duration` seconds of simulated time, across the following step() calls, then stops. The duration is
        /// rounded to whole timesteps (a push shorter than half a step does nothing), so the impulse given is
        /// force_f x (steps x timestep). Pushes add up; reset() ends them, a teleport does not. Throws sim::Error
        /// for a robot the world does not have, a force that is not finite or above MAX_PUSH_FORCE, or a duration
        /// that is not finite, negative or above MAX_PUSH_DURATION.
        void push(int robot, const Eigen::Vector3d& force_f, double duration);

        /// Back to the description's initial state: time 0, placements, servo targets, noise generator reseeded.
        void reset();

        /// The class every model geom is labelled with (index = MuJoCo geom id); the floor is FIELD (lines are
        /// found by projection).
        const std::vector<Label>& geom_labels() const { return geom_labels_; }
        /// MuJoCo camera id of a robot's head camera, and of the overview camera.
        int camera_id(int robot) const;
        int overview_camera_id() const { return overview_camera_; }
        /// The floor geom's id.
        int floor_geom() const { return floor_geom_; }

        /// Raw MuJoCo access for the renderer and tests; sync() brings derived quantities (positions of bodies,
        /// sensors) up to date with the current state.
        const mjModel_* model() const { return model_; }
        mjData_* data() const;
        void sync() const;

    private:
        struct RobotIndex;
        void draw_variations();
        void apply_servo(int robot, int servo, const ServoTarget& target);
        void apply_placement(int robot, const Eigen::Isometry3d& Hft, std::span<const double> joints);
        void level_on_ground(int robot, const Eigen::Vector2d& rTFf);
        void apply_pushes();
        void build();
        void release();
        void kinematics();
        bool step_guarded(int part);
        [[noreturn]] void fail(const std::string& what);
        void check_warnings(double before, bool first);
        void check_placements();
        void check_robot_placement(int robot, const Eigen::Vector3d& rTFf, std::span<const double> joints) const;
        std::string describe_index(int warning, int info) const;
        std::string describe_geom(int geom) const;
        std::string owner_of_body(int body) const;

        WorldDescription description_;
        field::FieldModel field_;
        std::string mjcf_;
        mjModel_* model_    = nullptr;
        mjData_* data_      = nullptr;
        mutable bool dirty_ = true;
        std::vector<RobotIndex> robots_;
        std::vector<Label> geom_labels_;
        int ball_qpos_           = 0;
        int ball_dof_            = 0;
        int overview_camera_     = -1;
        int floor_geom_          = -1;
        bool placements_checked_ = false;
        std::string failure_;  ///< why the simulation cannot go on; empty while it can
        struct Noise;
        std::unique_ptr<Noise> noise_;
    };

}  // namespace kestrel::sim
