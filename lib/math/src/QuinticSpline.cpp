// SPDX-License-Identifier: MIT
#include "kestrel/math/QuinticSpline.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace kestrel::math {

    QuinticSegment::QuinticSegment(const Knot& start, const Knot& end) : duration_(end.time - start.time) {
        // a zero or negative duration has no polynomial that matches both ends
        if (!(duration_ > 0.0)) {
            throw std::invalid_argument("QuinticSegment: knot times must increase (duration " +
                                        std::to_string(duration_) + " s)");
        }
        const double T  = duration_;
        const double T2 = T * T;
        const double T3 = T2 * T;
        const double dp = end.position - start.position;
        const double v0 = start.velocity;
        const double v1 = end.velocity;
        const double a0 = start.acceleration;
        const double a1 = end.acceleration;

        // closed-form coefficients of the quintic that matches p, v, a at t = 0 and t = T
        c_[0] = start.position;
        c_[1] = v0;
        c_[2] = 0.5 * a0;
        c_[3] = (20.0 * dp - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
        c_[4] = (-30.0 * dp + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T3 * T);
        c_[5] = (12.0 * dp - 6.0 * (v1 + v0) * T - (a0 - a1) * T2) / (2.0 * T3 * T2);
    }

    double QuinticSegment::position(double t) const {
        t = std::clamp(t, 0.0, duration_);
        return c_[0] + t * (c_[1] + t * (c_[2] + t * (c_[3] + t * (c_[4] + t * c_[5]))));
    }

    double QuinticSegment::velocity(double t) const {
        t = std::clamp(t, 0.0, duration_);
        return c_[1] + t * (2.0 * c_[2] + t * (3.0 * c_[3] + t * (4.0 * c_[4] + t * 5.0 * c_[5])));
    }

    double QuinticSegment::acceleration(double t) const {
        t = std::clamp(t, 0.0, duration_);
        return 2.0 * c_[2] + t * (6.0 * c_[3] + t * (12.0 * c_[4] + t * 20.0 * c_[5]));
    }

    PiecewiseQuintic::PiecewiseQuintic(std::span<const Knot> knots) {
        set(knots);
    }

    void PiecewiseQuintic::set(std::span<const Knot> knots) {
        // validate everything before touching the stored segments so a bad call leaves the spline intact
        if (knots.size() < 2 || knots.size() > MAX_KNOTS) {
            throw std::invalid_argument("PiecewiseQuintic: needs 2.." + std::to_string(MAX_KNOTS) + " knots, got " +
                                        std::to_string(knots.size()));
        }
        for (std::size_t i = 1; i < knots.size(); ++i) {
            if (!(knots[i].time > knots[i - 1].time)) {
                throw std::invalid_argument("PiecewiseQuintic: knot " + std::to_string(i) + " time " +
                                            std::to_string(knots[i].time) + " s is not after knot " +
                                            std::to_string(i - 1) + " time " + std::to_string(knots[i - 1].time) +
                                            " s");
            }
        }
        count_ = knots.size() - 1;
        for (std::size_t i = 0; i < count_; ++i) {
            segments_[i] = QuinticSegment(knots[i], knots[i + 1]);
            starts_[i]   = knots[i].time;
        }
        start_ = knots.front().time;
        end_   = knots.back().time;
    }

    std::size_t PiecewiseQuintic::locate(double t, double& local) const {
        // the last segment whose start is at or before t; times before the first knot fall into segment 0
        std::size_t i = 0;
        while (i + 1 < count_ && t >= starts_[i + 1]) {
            ++i;
        }
        local = t - starts_[i];
        return i;
    }

    double PiecewiseQuintic::position(double t) const {
        if (count_ == 0) {
            return 0.0;
        }
        double local        = 0.0;
        const std::size_t i = locate(t, local);
        return segments_[i].position(local);
    }

    double PiecewiseQuintic::velocity(double t) const {
        if (count_ == 0) {
            return 0.0;
        }
        double local        = 0.0;
        const std::size_t i = locate(t, local);
        return segments_[i].velocity(local);
    }

    double PiecewiseQuintic::acceleration(double t) const {
        if (count_ == 0) {
            return 0.0;
        }
        double local        = 0.0;
        const std::size_t i = locate(t, local);
        return segments_[i].acceleration(local);
    }

}  // namespace kestrel::math
