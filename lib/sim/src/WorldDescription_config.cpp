// SPDX-License-Identifier: MIT
#include "kestrel/sim/WorldDescription_config.hpp"

#include <set>

#include "kestrel/config/Config.hpp"
#include "kestrel/field/FieldDescription_config.hpp"

namespace kestrel::sim {

    namespace {
        constexpr std::size_t MAX_ROBOTS = 24;  ///< two full teams and their substitutes
    }                                           // namespace

    void read(config::Reader& r, BallDescription& b) {
        r.field("radius", b.radius, config::Range{0.01, 1.0}, "m")
            .field("mass", b.mass, config::Range{0.01, 5.0}, "kg")
            .field("sliding_friction", b.sliding_friction, config::Range{0.0, 5.0})
            .field("rolling_friction", b.rolling_friction, config::Range{0.0, 0.1}, "m")
            .field("spinning_friction", b.spinning_friction, config::Range{0.0, 0.1}, "m");
    }

    void read(config::Reader& r, NoiseDescription& n) {
        r.field("accelerometer", n.accelerometer, config::Range{0.0, 10.0}, "m/s^2")
            .field("accelerometer_bias", n.accelerometer_bias, config::Range{0.0, 5.0}, "m/s^2")
            .field("gyroscope", n.gyroscope, config::Range{0.0, 10.0}, "rad/s")
            .field("gyroscope_bias", n.gyroscope_bias, config::Range{0.0, 1.0}, "rad/s")
            .field("joint_position", n.joint_position, config::Range{0.0, 1.0}, "rad")
            .field("joint_backlash", n.joint_backlash, config::Range{0.0, 0.1}, "rad")
            .field("joint_velocity", n.joint_velocity, config::Range{0.0, 10.0}, "rad/s")
            .field("foot_touch", n.foot_touch, config::Range{0.0, 100.0}, "N")
            .field("foot_touch_scale", n.foot_touch_scale, config::Range{0.0, 0.5})
            .field("servo_target", n.servo_target, config::Range{0.0, 1.0}, "rad")
            .field("sensor_latency", n.sensor_latency, config::Range{0.0, 0.1}, "s")
            .field("control_latency", n.control_latency, config::Range{0.0, 0.1}, "s")
            .field("mass_variation", n.mass_variation, config::Range{0.0, 0.5})
            .field("friction_variation", n.friction_variation, config::Range{0.0, 0.5})
            .field("servo_variation", n.servo_variation, config::Range{0.0, 0.5});
    }

    void read(config::Reader& r, RobotPlacement& p) {
        r.field("prefix", p.prefix)
            .field("team", p.team, {{"red", Team::RED}, {"blue", Team::BLUE}})
            .field("pose", p.pose, "m, m, rad")
            .optional("joints", p.joints);  // left out: the robot's stand pose
        if (p.prefix.empty()) {
            r.fail("prefix", "every robot needs a non-empty name prefix");
        }
    }

    void read(config::Reader& r, WorldDescription& w) {
        r.object("field", w.field)
            .object("ball", w.ball)
            .field("ball_position", w.ball_position, "m")
            .list("robots", w.robots, MAX_ROBOTS)
            .field("timestep", w.timestep, config::Range{0.0001, 0.02}, "s")
            .field("solver_iterations", w.solver_iterations, config::Range{1, 1000})
            .field("seed", w.seed)
            .object("noise", w.noise)
            .field("overview_width", w.overview_width, config::Range{16, 4096}, "px")
            .field("overview_height", w.overview_height, config::Range{16, 4096}, "px");
        std::set<std::string> prefixes;
        for (const auto& p : w.robots) {
            if (!prefixes.insert(p.prefix).second) {
                r.fail("robots", "prefix '" + p.prefix + "' is used twice");
            }
        }
    }

    WorldDescription load_world(const std::filesystem::path& file) {
        return config::read_file<WorldDescription>(file);
    }

}  // namespace kestrel::sim
