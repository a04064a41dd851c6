// SPDX-License-Identifier: MIT
#include "kestrel/field/FieldModel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace kestrel::field {

    double distance(const LineSegment& segment, const Eigen::Vector2d& rPFf) {
        // project onto the segment and clamp to its ends
        const Eigen::Vector2d rBAf = segment.rBFf - segment.rAFf;
        const double length2       = rBAf.squaredNorm();
        const double s = length2 > 0.0 ? std::clamp((rPFf - segment.rAFf).dot(rBAf) / length2, 0.0, 1.0) : 0.0;
        return (rPFf - (segment.rAFf + s * rBAf)).norm();
    }

    double distance(const LineArc& arc, const Eigen::Vector2d& rPFf) {
        // inside the arc's angular span the radial distance is exact; outside, the nearer end point is
        const Eigen::Vector2d rPCf = rPFf - arc.rCFf;
        const double angle         = std::atan2(rPCf.y(), rPCf.x());
        const double two_pi        = 2.0 * std::numbers::pi;
        double a                   = angle;
        while (a < arc.start_angle) {
            a += two_pi;
        }
        while (a > arc.start_angle + two_pi) {
            a -= two_pi;
        }
        if (a <= arc.end_angle) {
            return std::abs(rPCf.norm() - arc.radius);
        }
        const Eigen::Vector2d start =
            arc.rCFf + arc.radius * Eigen::Vector2d(std::cos(arc.start_angle), std::sin(arc.start_angle));
        const Eigen::Vector2d end =
            arc.rCFf + arc.radius * Eigen::Vector2d(std::cos(arc.end_angle), std::sin(arc.end_angle));
        return std::min((rPFf - start).norm(), (rPFf - end).norm());
    }

    FieldModel::FieldModel(const FieldDescription& description) : description_(description) {
        validate(description_);
        const auto& f   = description_;
        const double hx = f.length / 2.0;
        const double hy = f.width / 2.0;
        auto segment    = [this](double ax, double ay, double bx, double by) {
            segments_.push_back({Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by)});
        };
        auto intersection = [this](IntersectionType type, double x, double y) {
            intersections_.push_back({type, Eigen::Vector2d(x, y)});
        };

        // boundary and halfway line
        segment(-hx, hy, hx, hy);
        segment(-hx, -hy, hx, -hy);
        segment(hx, -hy, hx, hy);
        segment(-hx, -hy, -hx, hy);
        segment(0.0, -hy, 0.0, hy);
        for (const double sx : {1.0, -1.0}) {
            for (const double sy : {1.0, -1.0}) {
                intersection(IntersectionType::L, sx * hx, sy * hy);
            }
        }
        intersection(IntersectionType::T, 0.0, hy);
        intersection(IntersectionType::T, 0.0, -hy);

        // goal and penalty areas at both ends: a front line parallel to the goal line and two side lines
        for (const double sx : {1.0, -1.0}) {
            for (const auto& [area_length, area_width] : {std::pair{f.goal_area_length, f.goal_area_width},
                                                          std::pair{f.penalty_area_length, f.penalty_area_width}}) {
                const double front = sx * (hx - area_length);
                const double side  = area_width / 2.0;
                segment(front, -side, front, side);
                segment(front, side, sx * hx, side);
                segment(front, -side, sx * hx, -side);
                for (const double sy : {1.0, -1.0}) {
                    intersection(IntersectionType::L, front, sy * side);
                    intersection(IntersectionType::T, sx * hx, sy * side);
                }
            }
        }

        // crosses: the centre mark and the two penalty marks
        const double arm = f.mark_size / 2.0;
        for (const double x : {0.0, hx - f.penalty_mark_distance, -(hx - f.penalty_mark_distance)}) {
            segment(x - arm, 0.0, x + arm, 0.0);
            segment(x, -arm, x, arm);
            intersection(IntersectionType::X, x, 0.0);
        }

        // centre circle and where it crosses the halfway line
        const double radius = f.centre_circle_diameter / 2.0;
        arcs_.push_back({Eigen::Vector2d::Zero(), radius, 0.0, 2.0 * std::numbers::pi});
        intersection(IntersectionType::X, 0.0, radius);
        intersection(IntersectionType::X, 0.0, -radius);

        // posts stand on the goal lines with their inner edges goal.width apart
        const double post_y = f.goal.width / 2.0 + f.goal.post_diameter / 2.0;
        goal_posts_         = {GoalPost{Eigen::Vector2d(hx, -post_y), true},
                               GoalPost{Eigen::Vector2d(hx, post_y), true},
                               GoalPost{Eigen::Vector2d(-hx, -post_y), false},
                               GoalPost{Eigen::Vector2d(-hx, post_y), false}};
    }

    double FieldModel::distance_to_line(const Eigen::Vector2d& rPFf) const {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& s : segments_) {
            nearest = std::min(nearest, distance(s, rPFf));
        }
        for (const auto& a : arcs_) {
            nearest = std::min(nearest, distance(a, rPFf));
        }
        return nearest;
    }

    bool FieldModel::on_line(const Eigen::Vector2d& rPFf) const {
        return distance_to_line(rPFf) <= description_.line_width / 2.0;
    }

    Eigen::Vector2d FieldModel::ground_half_extents() const {
        return {description_.length / 2.0 + description_.border_strip_width,
                description_.width / 2.0 + description_.border_strip_width};
    }

}  // namespace kestrel::field
