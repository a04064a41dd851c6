// SPDX-License-Identifier: MIT
#include "kestrel/walk/WalkConfig_config.hpp"

#include "kestrel/config/Config.hpp"

namespace kestrel::walk {

    void read(config::Reader& r, StepConfig& c) {
        r.field("limits", c.limits, config::Range{1e-4, 1.0}, "(m, m, rad)")
            .field("height", c.height, config::Range{0.0, 0.2}, "m")
            .field("width", c.width, config::Range{0.05, 0.5}, "m")
            .field("apex_ratio", c.apex_ratio, config::Range{0.05, 0.95});
    }

    void read(config::Reader& r, TorsoConfig& c) {
        r.field("height", c.height, config::Range{0.2, 0.6}, "m")
            .field("pitch", c.pitch, config::Range{-0.8, 0.8}, "rad")
            .field("position_offset", c.position_offset, config::Range{-0.2, 0.2}, "m")
            .field("sway_offset", c.sway_offset, config::Range{-0.3, 0.3}, "m")
            .field("sway_ratio", c.sway_ratio, config::Range{0.05, 0.95})
            .field("final_position_ratio", c.final_position_ratio, config::Range{0.0, 1.0})
            .field("start_sway_offset", c.start_sway_offset, config::Range{-0.3, 0.3}, "m")
            .field("offset_per_speed", c.offset_per_speed, config::Range{-1.0, 1.0}, "s")
            .field("pitch_per_speed", c.pitch_per_speed, config::Range{-3.0, 3.0}, "rad s/m");
    }

    void read(config::Reader& r, WalkConfig& c) {
        r.field("period", c.period, config::Range{0.1, 2.0}, "s")
            .object("step", c.step)
            .object("torso", c.torso)
            .field("acceleration", c.acceleration, config::Range{1e-3, 20.0}, "(m/s^2, m/s^2, rad/s^2)")
            .field("only_switch_when_planted", c.only_switch_when_planted);
        // relations between keys that single ranges cannot express
        try {
            validate(c);
        } catch (const std::invalid_argument& e) {
            r.fail(e.what());
        }
    }

}  // namespace kestrel::walk
