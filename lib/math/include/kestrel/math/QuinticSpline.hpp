// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <span>

namespace kestrel::math {

    /// One boundary condition of a 1-D spline: position, velocity and acceleration at a time.
    struct Knot {
        double time         = 0.0;  ///< s
        double position     = 0.0;  ///< unit of the quantity (m or rad)
        double velocity     = 0.0;  ///< unit/s
        double acceleration = 0.0;  ///< unit/s^2
    };

    /// A quintic polynomial p(t) = c0 + c1 t + ... + c5 t^5 on [0, duration] that matches position, velocity and
    /// acceleration at both ends.
    class QuinticSegment {
    public:
        QuinticSegment() = default;
        /// Fits the segment between two knots; the duration is `end.time - start.time` and must be > 0.
        QuinticSegment(const Knot& start, const Knot& end);

        /// Local time in [0, duration] (clamped); s.
        [[nodiscard]] double position(double t) const;
        [[nodiscard]] double velocity(double t) const;
        [[nodiscard]] double acceleration(double t) const;
        [[nodiscard]] double duration() const { return duration_; }
        [[nodiscard]] const std::array<double, 6>& coefficients() const { return c_; }

    private:
        std::array<double, 6> c_{};
        double duration_ = 0.0;
    };

    /// A piecewise quintic spline through up to MAX_KNOTS knots with strictly increasing times. Evaluation clamps
    /// beyond the first and last knot. Fixed capacity: setting and evaluating never allocate.
    class PiecewiseQuintic {
    public:
        static constexpr std::size_t MAX_KNOTS = 8;

        PiecewiseQuintic() = default;
        /// Throws std::invalid_argument for fewer than 2 or more than MAX_KNOTS knots, or times not increasing.
        explicit PiecewiseQuintic(std::span<const Knot> knots);
        /// Same as the constructor, reusing this object's storage.
        void set(std::span<const Knot> knots);

        /// Absolute time t (s), clamped to [first knot, last knot].
        [[nodiscard]] double position(double t) const;
        [[nodiscard]] double velocity(double t) const;
        [[nodiscard]] double acceleration(double t) const;
        [[nodiscard]] double start_time() const { return start_; }
        [[nodiscard]] double end_time() const { return end_; }
        [[nodiscard]] std::size_t segment_count() const { return count_; }

    private:
        /// Index of the segment that holds t, and t relative to its start.
        [[nodiscard]] std::size_t locate(double t, double& local) const;

        std::array<QuinticSegment, MAX_KNOTS - 1> segments_{};
        std::array<double, MAX_KNOTS - 1> starts_{};
        std::size_t count_ = 0;
        double start_      = 0.0;
        double end_        = 0.0;
    };

}  // namespace kestrel::math
