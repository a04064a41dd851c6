// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace kestrel::field {

    /// The goal's dimensions (Humanoid League KidSize defaults, Law 1).
    struct GoalDescription {
        double width           = 2.6;   ///< m, between the inner edges of the posts
        double depth           = 0.6;   ///< m, from the goal line to the back of the net
        double crossbar_height = 1.2;   ///< m, ground to the lower edge of the crossbar
        double post_diameter   = 0.10;  ///< m, posts and crossbar are cylinders of this diameter
    };

    /// Every dimension of a soccer field. Defaults are the Humanoid League KidSize field (rules 2022-2025).
    /// Lines are described by their centrelines: the touch lines lie at y = +-width/2, the goal lines at
    /// x = +-length/2, in the field frame {f} (origin at the centre mark, x towards our own goal, z up).
    struct FieldDescription {
        double length                 = 9.0;   ///< m, touch line length (along x)
        double width                  = 6.0;   ///< m, goal line length (along y)
        double line_width             = 0.05;  ///< m, every painted line
        double border_strip_width     = 1.0;   ///< m, grass outside the lines on every side
        double centre_circle_diameter = 1.5;   ///< m, of the circle's centreline
        double goal_area_length       = 1.0;   ///< m, into the field from the goal line
        double goal_area_width        = 3.0;   ///< m, along the goal line
        double penalty_area_length    = 2.0;   ///< m, into the field from the goal line
        double penalty_area_width     = 5.0;   ///< m, along the goal line
        double penalty_mark_distance  = 1.5;   ///< m, from the goal line's midpoint
        double mark_size              = 0.1;   ///< m, length of each bar of the penalty and centre crosses
        GoalDescription goal{};
    };

    /// One reason a field description is impossible: the key path of the offending value and what is wrong.
    struct Problem {
        std::string key;      ///< e.g. "goal.width"
        std::string message;  ///< e.g. "2.6 m goal is wider than the 2 m field"
    };

    /// Every problem with `field` (empty when it is a possible field): non-positive or non-finite sizes, areas
    /// wider or longer than the field, a goal wider than its field or narrower than nothing, marks outside the
    /// field, a centre circle that does not fit.
    std::vector<Problem> problems(const FieldDescription& field);

    /// Thrown by validate(): what() lists every problem as "field.<key>: <message>", separated by "; ".
    class InvalidField : public std::invalid_argument {
    public:
        explicit InvalidField(std::vector<Problem> problems);
        const std::vector<Problem>& problems() const { return problems_; }

    private:
        std::vector<Problem> problems_;
    };

    /// Throws InvalidField when problems(field) is not empty.
    void validate(const FieldDescription& field);

}  // namespace kestrel::field
