// SPDX-License-Identifier: MIT
#include "kestrel/field/FieldDescription.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace kestrel::field {

    namespace {

        std::string metres(double value) {
            std::ostringstream out;
            out << value << " m";
            return out.str();
        }

        std::string joined(const std::vector<Problem>& problems) {
            std::string text;
            for (const auto& p : problems) {
                if (!text.empty()) {
                    text += "; ";
                }
                text += "field." + p.key + ": " + p.message;
            }
            return text;
        }

    }  // namespace

    std::vector<Problem> problems(const FieldDescription& f) {
        std::vector<Problem> out;

        // every size must be a positive finite number before relations between them mean anything
        const std::pair<const char*, double> sizes[] = {
            {"length", f.length},
            {"width", f.width},
            {"line_width", f.line_width},
            {"centre_circle_diameter", f.centre_circle_diameter},
            {"goal_area_length", f.goal_area_length},
            {"goal_area_width", f.goal_area_width},
            {"penalty_area_length", f.penalty_area_length},
            {"penalty_area_width", f.penalty_area_width},
            {"penalty_mark_distance", f.penalty_mark_distance},
            {"mark_size", f.mark_size},
            {"goal.width", f.goal.width},
            {"goal.depth", f.goal.depth},
            {"goal.crossbar_height", f.goal.crossbar_height},
            {"goal.post_diameter", f.goal.post_diameter},
        };
        for (const auto& [key, value] : sizes) {
            if (!std::isfinite(value) || value <= 0.0) {
                out.push_back({key, "expected a positive size, got " + metres(value)});
            }
        }
        if (!std::isfinite(f.border_strip_width) || f.border_strip_width < 0.0) {
            out.push_back({"border_strip_width", "expected a size >= 0, got " + metres(f.border_strip_width)});
        }
        if (!out.empty()) {
            return out;
        }

        // lines must be thin compared with what they bound
        const double smallest = std::min({f.goal_area_length, f.goal_area_width, f.centre_circle_diameter});
        if (f.line_width >= smallest / 2.0) {
            out.push_back({"line_width",
                           metres(f.line_width) + " lines would merge the " + metres(smallest) + " areas they bound"});
        }

        // the goal stands inside the goal line, between the touch lines
        const double goal_outer = f.goal.width + 2.0 * f.goal.post_diameter;
        if (goal_outer >= f.width) {
            out.push_back({"goal.width",
                           metres(f.goal.width) + " goal (" + metres(goal_outer) +
                               " with its posts) is not narrower than the " + metres(f.width) + " field"});
        }
        if (f.goal.depth > f.border_strip_width && f.border_strip_width > 0.0) {
            out.push_back(
                {"goal.depth",
                 metres(f.goal.depth) + " goal does not fit in the " + metres(f.border_strip_width) + " border strip"});
        }

        // areas nest: goal area inside the penalty area inside one half of the field
        if (f.goal_area_width >= f.width) {
            out.push_back({"goal_area_width",
                           metres(f.goal_area_width) + " is not narrower than the " + metres(f.width) + " field"});
        }
        if (f.penalty_area_width >= f.width) {
            out.push_back({"penalty_area_width",
                           metres(f.penalty_area_width) + " is not narrower than the " + metres(f.width) + " field"});
        }
        if (f.goal_area_length >= f.length / 2.0) {
            out.push_back({"goal_area_length",
                           metres(f.goal_area_length) + " does not fit in a " + metres(f.length / 2.0) + " half"});
        }
        if (f.penalty_area_length >= f.length / 2.0) {
            out.push_back({"penalty_area_length",
                           metres(f.penalty_area_length) + " does not fit in a " + metres(f.length / 2.0) + " half"});
        }
        if (f.goal_area_width > f.penalty_area_width || f.goal_area_length > f.penalty_area_length) {
            out.push_back({"goal_area_width",
                           "the goal area (" + metres(f.goal_area_length) + " x " + metres(f.goal_area_width) +
                               ") is larger than the penalty area (" + metres(f.penalty_area_length) + " x " +
                               metres(f.penalty_area_width) + ")"});
        }
        if (f.goal_area_width <= goal_outer) {
            out.push_back(
                {"goal_area_width",
                 metres(f.goal_area_width) + " goal area does not enclose the " + metres(goal_outer) + " goal"});
        }

        // marks and circle lie inside the field
        if (f.penalty_mark_distance + f.mark_size / 2.0 >= f.length / 2.0) {
            out.push_back(
                {"penalty_mark_distance",
                 metres(f.penalty_mark_distance) + " puts the mark outside a " + metres(f.length / 2.0) + " half"});
        }
        if (f.centre_circle_diameter >= std::min(f.width, f.length / 2.0)) {
            out.push_back({"centre_circle_diameter",
                           metres(f.centre_circle_diameter) + " circle does not fit in the " + metres(f.length) +
                               " x " + metres(f.width) + " field"});
        }
        if (f.mark_size >= f.centre_circle_diameter / 2.0) {
            out.push_back({"mark_size",
                           metres(f.mark_size) + " marks would reach the " + metres(f.centre_circle_diameter) +
                               " centre circle"});
        }
        return out;
    }

    InvalidField::InvalidField(std::vector<Problem> problems)
        : std::invalid_argument(joined(problems)), problems_(std::move(problems)) {}

    void validate(const FieldDescription& field) {
        auto found = problems(field);
        if (!found.empty()) {
            throw InvalidField(std::move(found));
        }
    }

}  // namespace kestrel::field
