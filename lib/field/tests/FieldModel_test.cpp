// SPDX-License-Identifier: MIT
#include "kestrel/field/FieldModel.hpp"

#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace kestrel::field {
    namespace {

        int count(const FieldModel& m, IntersectionType type) {
            return static_cast<int>(std::count_if(m.intersections().begin(),
                                                  m.intersections().end(),
                                                  [type](const Intersection& i) { return i.type == type; }));
        }

        bool has_intersection(const FieldModel& m, IntersectionType type, double x, double y) {
            return std::any_of(m.intersections().begin(), m.intersections().end(), [&](const Intersection& i) {
                return i.type == type && (i.rIFf - Eigen::Vector2d(x, y)).norm() < 1e-12;
            });
        }

        TEST(FieldModel, KidSizeLandmarks) {
            const FieldModel m{FieldDescription{}};
            // 4 field + 4 goal-area + 4 penalty-area corners; 2 halfway + 4 goal-area + 4 penalty-area joins;
            // centre, 2 circle crossings, 2 penalty marks
            EXPECT_EQ(count(m, IntersectionType::L), 12);
            EXPECT_EQ(count(m, IntersectionType::T), 10);
            EXPECT_EQ(count(m, IntersectionType::X), 5);
            EXPECT_TRUE(has_intersection(m, IntersectionType::L, 3.5, 1.5));
            EXPECT_TRUE(has_intersection(m, IntersectionType::L, -2.5, -2.5));
            EXPECT_TRUE(has_intersection(m, IntersectionType::T, 4.5, -1.5));
            EXPECT_TRUE(has_intersection(m, IntersectionType::T, 0.0, 3.0));
            EXPECT_TRUE(has_intersection(m, IntersectionType::X, 0.0, 0.75));
            EXPECT_TRUE(has_intersection(m, IntersectionType::X, -3.0, 0.0));
            EXPECT_FALSE(has_intersection(m, IntersectionType::X, 3.5, 0.0));
        }

        TEST(FieldModel, IntersectionsLieOnLines) {
            const FieldModel m{FieldDescription{}};
            for (const auto& i : m.intersections()) {
                EXPECT_LT(m.distance_to_line(i.rIFf), 1e-12) << i.rIFf.transpose();
            }
        }

        TEST(FieldModel, GoalPostCentres) {
            const FieldModel m{FieldDescription{}};
            // post centres at x = +-L/2, y = +-(goal width / 2 + post diameter / 2)
            EXPECT_TRUE(m.goal_posts()[0].own_goal);
            EXPECT_FALSE(m.goal_posts()[3].own_goal);
            EXPECT_NEAR((m.goal_posts()[0].rPFf - Eigen::Vector2d(4.5, -1.35)).norm(), 0.0, 1e-12);
            EXPECT_NEAR((m.goal_posts()[1].rPFf - Eigen::Vector2d(4.5, 1.35)).norm(), 0.0, 1e-12);
            EXPECT_NEAR((m.goal_posts()[3].rPFf - Eigen::Vector2d(-4.5, 1.35)).norm(), 0.0, 1e-12);
        }

        TEST(FieldModel, OnLineMatchesGeometry) {
            const FieldModel m{FieldDescription{}};
            // 2.4 cm from the touch line centreline is paint, 2.6 cm is grass
            EXPECT_TRUE(m.on_line({1.0, 3.024}));
            EXPECT_FALSE(m.on_line({1.0, 3.026}));
            EXPECT_TRUE(m.on_line({1.0, 2.976}));
            // the centre circle: radius 0.75
            const double c = std::cos(0.3), s = std::sin(0.3);
            EXPECT_TRUE(m.on_line({0.77 * c, 0.77 * s}));
            EXPECT_FALSE(m.on_line({0.78 * c, 0.78 * s}));
            // penalty cross bars are 0.1 m long
            EXPECT_TRUE(m.on_line({3.0 + 0.049, 0.0}));
            EXPECT_FALSE(m.on_line({3.0 + 0.08, 0.0}));
            EXPECT_FALSE(m.on_line({2.0, 1.0}));
            EXPECT_FALSE(m.on_line({5.0, 0.0}));
        }

        TEST(FieldModel, DistanceAgreesWithBruteForceSampling) {
            // sample every primitive densely; the analytic distance must equal the sampled minimum to the spacing
            const FieldModel m{FieldDescription{}};
            std::vector<Eigen::Vector2d> samples;
            for (const auto& s : m.segments()) {
                for (int i = 0; i <= 2000; ++i) {
                    samples.push_back(s.rAFf + (s.rBFf - s.rAFf) * (i / 2000.0));
                }
            }
            for (const auto& a : m.arcs()) {
                for (int i = 0; i <= 4000; ++i) {
                    const double t = a.start_angle + (a.end_angle - a.start_angle) * (i / 4000.0);
                    samples.push_back(a.rCFf + a.radius * Eigen::Vector2d(std::cos(t), std::sin(t)));
                }
            }
            std::mt19937 rng(7);
            std::uniform_real_distribution<double> x(-5.5, 5.5), y(-4.0, 4.0);
            for (int k = 0; k < 200; ++k) {
                const Eigen::Vector2d p(x(rng), y(rng));
                double brute = 1e9;
                for (const auto& q : samples) {
                    brute = std::min(brute, (p - q).norm());
                }
                // the densest spacing is 9 m / 2000 = 4.5 mm, so sampling overestimates by at most 2.3 mm
                EXPECT_LE(m.distance_to_line(p), brute + 1e-12);
                EXPECT_GE(m.distance_to_line(p), brute - 2.3e-3);
            }
        }

        TEST(FieldModel, ArcSpanIsRespected) {
            const LineArc half{Eigen::Vector2d::Zero(), 1.0, 0.0, std::numbers::pi};
            EXPECT_NEAR(distance(half, {0.0, 2.0}), 1.0, 1e-12);              // inside the span: radial distance
            EXPECT_NEAR(distance(half, {0.0, -1.0}), std::sqrt(2.0), 1e-12);  // outside: nearer end point
        }

        TEST(FieldModel, ConfigurableDimensionsMoveTheLines) {
            FieldDescription f;
            f.length = 7.0;
            f.width  = 5.5;
            const FieldModel m{f};
            EXPECT_TRUE(m.on_line({0.0, 2.75}));
            EXPECT_FALSE(m.on_line({0.0, 3.0}));
            EXPECT_TRUE(has_intersection(m, IntersectionType::L, 3.5, 2.75));
            EXPECT_NEAR(m.ground_half_extents().x(), 4.5, 1e-12);
        }

        TEST(FieldModel, RejectsImpossibleField) {
            FieldDescription f;
            f.width = -1.0;
            EXPECT_THROW(FieldModel{f}, InvalidField);
        }

    }  // namespace
}  // namespace kestrel::field
