// SPDX-License-Identifier: MIT
#include "kestrel/math/QuinticSpline.hpp"

#include <array>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace kestrel::math {
    namespace {

        TEST(QuinticSegment, MatchesPositionVelocityAccelerationAtBothEnds) {
            std::mt19937 rng(7);
            std::uniform_real_distribution<double> u(-2.0, 2.0);
            for (int trial = 0; trial < 200; ++trial) {
                const Knot a{0.3, u(rng), u(rng), u(rng)};
                const Knot b{0.3 + 0.1 + 0.5 * (u(rng) + 2.0), u(rng), u(rng), u(rng)};
                const QuinticSegment s(a, b);
                const double T = b.time - a.time;
                EXPECT_NEAR(s.position(0.0), a.position, 1e-12);
                EXPECT_NEAR(s.velocity(0.0), a.velocity, 1e-12);
                EXPECT_NEAR(s.acceleration(0.0), a.acceleration, 1e-12);
                EXPECT_NEAR(s.position(T), b.position, 1e-9);
                EXPECT_NEAR(s.velocity(T), b.velocity, 1e-9);
                EXPECT_NEAR(s.acceleration(T), b.acceleration, 1e-8);
            }
        }

        TEST(QuinticSegment, DerivativesAgreeWithFiniteDifferences) {
            const QuinticSegment s(Knot{0.0, 0.1, -0.4, 2.0}, Knot{0.7, -0.3, 0.8, -1.0});
            const double h = 1e-6;
            for (double t = 0.05; t < 0.65; t += 0.05) {
                EXPECT_NEAR(s.velocity(t), (s.position(t + h) - s.position(t - h)) / (2 * h), 1e-6);
                EXPECT_NEAR(s.acceleration(t), (s.velocity(t + h) - s.velocity(t - h)) / (2 * h), 1e-5);
            }
        }

        TEST(QuinticSegment, RejectsNonPositiveDuration) {
            EXPECT_THROW(QuinticSegment(Knot{1.0, 0, 0, 0}, Knot{1.0, 1, 0, 0}), std::invalid_argument);
            EXPECT_THROW(QuinticSegment(Knot{1.0, 0, 0, 0}, Knot{0.5, 1, 0, 0}), std::invalid_argument);
        }

        TEST(PiecewiseQuintic, PassesThroughEveryKnotAndIsC2AtTheJoins) {
            const std::array<Knot, 3> knots{
                Knot{0.0, 0.0, 0.0, 0.0}, Knot{0.128, 0.085, 0.3, 0.0}, Knot{0.32, 0.0, 0.0, 0.0}};
            const PiecewiseQuintic p(knots);
            ASSERT_EQ(p.segment_count(), 2U);
            for (const Knot& k : knots) {
                EXPECT_NEAR(p.position(k.time), k.position, 1e-12);
                EXPECT_NEAR(p.velocity(k.time), k.velocity, 1e-10);
                EXPECT_NEAR(p.acceleration(k.time), k.acceleration, 1e-8);
            }
            // left and right limits at the middle knot agree in position, velocity and acceleration
            const double e = 1e-9;
            const double t = knots[1].time;
            EXPECT_NEAR(p.position(t - e), p.position(t + e), 1e-8);
            EXPECT_NEAR(p.velocity(t - e), p.velocity(t + e), 1e-6);
            EXPECT_NEAR(p.acceleration(t - e), p.acceleration(t + e), 1e-4);
        }

        TEST(PiecewiseQuintic, ClampsOutsideTheKnots) {
            const std::array<Knot, 2> knots{Knot{1.0, 2.0, 0.0, 0.0}, Knot{2.0, 5.0, 0.0, 0.0}};
            const PiecewiseQuintic p(knots);
            EXPECT_DOUBLE_EQ(p.position(-3.0), 2.0);
            EXPECT_DOUBLE_EQ(p.position(10.0), 5.0);
            EXPECT_NEAR(p.position(1.5), 3.5, 1e-12);  // symmetric rest-to-rest move passes the midpoint at half time
        }

        TEST(PiecewiseQuintic, RejectsBadKnotListsAndKeepsItsOldShape) {
            const std::array<Knot, 2> good{Knot{0.0, 0.0, 0, 0}, Knot{1.0, 1.0, 0, 0}};
            PiecewiseQuintic p(good);
            const std::array<Knot, 1> one{Knot{0.0, 0.0, 0, 0}};
            EXPECT_THROW(p.set(one), std::invalid_argument);
            const std::array<Knot, 3> unordered{Knot{0.0, 0, 0, 0}, Knot{0.5, 0, 0, 0}, Knot{0.5, 1, 0, 0}};
            EXPECT_THROW(p.set(unordered), std::invalid_argument);
            EXPECT_NEAR(p.position(1.0), 1.0, 1e-12);
        }

    }  // namespace
}  // namespace kestrel::math
