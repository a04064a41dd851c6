// SPDX-License-Identifier: MIT
#include "kestrel/field/FieldDescription_config.hpp"

#include "kestrel/config/Config.hpp"

namespace kestrel::field {

    void read(config::Reader& r, GoalDescription& goal) {
        r.field("width", goal.width, "m")
            .field("depth", goal.depth, "m")
            .field("crossbar_height", goal.crossbar_height, "m")
            .field("post_diameter", goal.post_diameter, "m");
    }

    void read(config::Reader& r, FieldDescription& field) {
        r.field("length", field.length, "m")
            .field("width", field.width, "m")
            .field("line_width", field.line_width, "m")
            .field("border_strip_width", field.border_strip_width, "m")
            .field("centre_circle_diameter", field.centre_circle_diameter, "m")
            .field("goal_area_length", field.goal_area_length, "m")
            .field("goal_area_width", field.goal_area_width, "m")
            .field("penalty_area_length", field.penalty_area_length, "m")
            .field("penalty_area_width", field.penalty_area_width, "m")
            .field("penalty_mark_distance", field.penalty_mark_distance, "m")
            .field("mark_size", field.mark_size, "m")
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
