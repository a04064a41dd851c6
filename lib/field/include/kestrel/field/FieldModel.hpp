// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "kestrel/field/FieldDescription.hpp"

namespace kestrel::field {

    /// A straight painted line, by its centreline, in the field frame {f}.
    struct LineSegment {
        Eigen::Vector2d rAFf;  ///< (m) one end of the centreline
        Eigen::Vector2d rBFf;  ///< (m) the other end
    };

    /// A circular painted line (the centre circle), by its centreline, in {f}. Angles are counter-clockwise
    /// from +x; a full circle runs from 0 to 2 pi.
    struct LineArc {
        Eigen::Vector2d rCFf;  ///< (m) centre
        double radius;         ///< m, of the centreline
        double start_angle;    ///< rad
        double end_angle;      ///< rad, > start_angle
    };

    /// How lines meet at a landmark.
    enum class IntersectionType { L, T, X };

    /// A typed line intersection (corner, T junction or crossing), a landmark for localisation.
    struct Intersection {
        IntersectionType type;
        Eigen::Vector2d rIFf;  ///< (m) where the centrelines meet
    };

    /// One goal post, standing on the goal line.
    struct GoalPost {
        Eigen::Vector2d rPFf;  ///< (m) centre of the post's foot
        bool own_goal;         ///< true for the goal at x = +length/2 (ours; {f} x points towards it)
    };

    /// The field's line model, derived once from a validated description. Immutable; all geometry is exact
    /// (no raster): segments, arcs, intersections and the goal posts.
    class FieldModel {
    public:
        /// Validates `description` (throws InvalidField) and derives the line model.
        explicit FieldModel(const FieldDescription& description);

        const FieldDescription& description() const { return description_; }
        /// Touch lines, goal lines, halfway line, goal- and penalty-area lines, penalty and centre crosses.
        const std::vector<LineSegment>& segments() const { return segments_; }
        /// The centre circle.
        const std::vector<LineArc>& arcs() const { return arcs_; }
        /// L: field, goal-area and penalty-area corners; T: lines meeting the touch and goal lines;
        /// X: centre mark, circle/halfway crossings, penalty marks.
        const std::vector<Intersection>& intersections() const { return intersections_; }
        /// Four posts: own goal at -y, own goal at +y, opponent goal at -y, opponent goal at +y.
        const std::array<GoalPost, 4>& goal_posts() const { return goal_posts_; }

        /// m, distance from rPFf to the nearest line centreline.
        double distance_to_line(const Eigen::Vector2d& rPFf) const;
        /// True when rPFf lies on painted line (within line_width / 2 of a centreline).
        bool on_line(const Eigen::Vector2d& rPFf) const;
        /// Half extents (m) of the ground including the border strip: |x| <= first, |y| <= second.
        Eigen::Vector2d ground_half_extents() const;

    private:
        FieldDescription description_;
        std::vector<LineSegment> segments_;
        std::vector<LineArc> arcs_;
        std::vector<Intersection> intersections_;
        std::array<GoalPost, 4> goal_posts_{};
    };

    /// m, distance from rPFf to the segment's centreline.
    double distance(const LineSegment& segment, const Eigen::Vector2d& rPFf);
    /// m, distance from rPFf to the arc's centreline.
    double distance(const LineArc& arc, const Eigen::Vector2d& rPFf);

}  // namespace kestrel::field
