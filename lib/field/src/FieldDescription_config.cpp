// SPDX-License-Identifier: MIT
#include "kestrel/field/FieldDescription_config.hpp"

#include "kestrel/config/Config.hpp"

namespace kestrel::field {

    namespace {
        // the league's largest field (AdultSize, 14 x 9 m) with a margin; docs/sim.md "Field"
        constexpr double MAX_LENGTH = 30.0;  ///< m
        constexpr double MAX_WIDTH  = 20.0;  ///< m
        constexpr double MAX_BORDER = 5.0;   ///< m
    }                                        // namespace

    void read(config::Reader& r, GoalDescription& goal) {
        r.field("width", goal.width, config::Range{0.1, MAX_WIDTH}, "m")
            .field("depth", goal.depth, config::Range{0.0, 5.0}, "m")
            .field("crossbar_height", goal.crossbar_height, config::Range{0.1, 5.0}, "m")
            .field("post_diameter", goal.post_diameter, config::Range{0.01, 1.0}, "m");
    }

    void read(config::Reader& r, FieldDescription& field) {
        // every size bounded: the renderer's textures and the line model grow with the field's area
        const config::Range<double> length{0.0, MAX_LENGTH};
        const config::Range<double> across{0.0, MAX_WIDTH};
        r.field("length", field.length, config::Range{1.0, MAX_LENGTH}, "m")
            .field("width", field.width, config::Range{1.0, MAX_WIDTH}, "m")
            .field("line_width", field.line_width, config::Range{0.01, 0.5}, "m")
            .field("border_strip_width", field.border_strip_width, config::Range{0.0, MAX_BORDER}, "m")
            .field("centre_circle_diameter", field.centre_circle_diameter, across, "m")
            .field("goal_area_length", field.goal_area_length, length, "m")
            .field("goal_area_width", field.goal_area_width, across, "m")
            .field("penalty_area_length", field.penalty_area_length, length, "m")
            .field("penalty_area_width", field.penalty_area_width, across, "m")
            .field("penalty_mark_distance", field.penalty_mark_distance, length, "m")
            .field("mark_size", field.mark_size, config::Range{0.0, 1.0}, "m")
            .object("goal", field.goal);

        // relations between keys are checked here so the error names the file and the key
        const auto found = problems(field);
        if (!found.empty()) {
            r.fail(found.front().key, found.front().message);
        }
    }

    FieldDescription load_field(const std::filesystem::path& file) {
        return config::read_file<FieldDescription>(file);
    }

}  // namespace kestrel::field
