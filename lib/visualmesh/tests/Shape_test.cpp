// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Shape.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace kestrel::visualmesh {
    namespace {

        // the 2018 tangent recurrence: each ball visually touches the previous one
        double next_phi(double phi, double r, double h) {
            return 2.0 * std::atan(r / (std::cos(phi) * (h - r)) + std::tan(phi)) - phi;
        }

        TEST(Shape, PhiClosedFormMatchesRecurrence) {
            for (double h : {0.3, 0.5, 1.0, 1.5}) {
                for (double r : {0.05, 0.095}) {
                    const Shape sphere{ShapeKind::SPHERE, r};
                    double phi = 0.0;
                    for (int i = 1; i <= 50; ++i) {
                        phi = next_phi(phi, r, h);
                        EXPECT_NEAR(sphere.phi(i, h), phi, 1e-12) << "h " << h << " r " << r << " i " << i;
                    }
                }
            }
        }

        TEST(Shape, FractionalStepsMatchEffectiveRadiusRecurrence) {
            for (double h : {0.3, 0.5, 1.0, 1.5}) {
                for (double r : {0.05, 0.095}) {
                    for (int k : {2, 4, 6}) {
                        const Shape sphere{ShapeKind::SPHERE, r};
                        const double r_e = 0.5 * h * (1.0 - std::pow(1.0 - 2.0 * r / h, 1.0 / k));
                        double phi       = 0.0;
                        for (int i = 1; i <= 50; ++i) {
                            phi = next_phi(phi, r_e, h);
                            EXPECT_NEAR(sphere.phi(static_cast<double>(i) / k, h), phi, 1e-12);
                        }
                    }
                }
            }
        }

        TEST(Shape, NPhiRoundTrip) {
            // n(phi(n)) = n for n in [0, 200] wherever phi is still resolvable in double (ground range < 1 km)
            for (const Shape& shape : {Shape{ShapeKind::SPHERE, 0.095}, Shape{ShapeKind::CIRCLE, 0.095}}) {
                for (double h : {0.5, 1.0, 1.5}) {
                    int tested = 0;
                    for (double n = 0.0; n <= 200.0; n += 0.125) {
                        const double phi = shape.phi(n, h);
                        if (h * std::tan(phi) > 1000.0) {
                            break;
                        }
                        EXPECT_NEAR(shape.n(phi, h), n, 1e-9 * std::max(1.0, n));
                        ++tested;
                    }
                    EXPECT_GT(tested, 100);
                }
            }
        }

        TEST(Shape, KRatioMatchesNSpanAtAnotherHeight) {
            // a ray at n jumps for height h0 is at n / K(h0, h1) jumps for height h1: a mesh with k rays per object
            // at h0 has k K(h0, h1) rays per object at h1
            for (const Shape& shape : {Shape{ShapeKind::SPHERE, 0.095}, Shape{ShapeKind::CIRCLE, 0.095}}) {
                for (auto [h0, h1] : {std::pair{0.5, 0.6}, std::pair{1.0, 0.8}, std::pair{0.7, 1.2}}) {
                    for (double n : {1.0, 5.0, 20.0}) {
                        const double phi = shape.phi(n, h0);
                        EXPECT_NEAR(shape.n(phi, h1), n / shape.k_ratio(h0, h1), 1e-9 * n);
                    }
                }
            }
        }

        TEST(Shape, DeltaThetaNearOriginAndFar) {
            const Shape sphere{ShapeKind::SPHERE, 0.095};
            EXPECT_DOUBLE_EQ(sphere.delta_theta(0.0, 1.0), 2.0 * std::numbers::pi);
            EXPECT_DOUBLE_EQ(sphere.delta_theta(0.5, 1.0), std::numbers::pi);
            // far out it is the angular width of a ball whose centre is at ground range (h - r) tan(phi)
            const double phi = sphere.phi(10.0, 1.0);
            EXPECT_DOUBLE_EQ(sphere.delta_theta(10.0, 1.0), 2.0 * std::asin(0.095 / (0.905 * std::tan(phi))));
        }

        TEST(Shape, CircleClosedForms) {
            const Shape circle{ShapeKind::CIRCLE, 0.1};
            EXPECT_DOUBLE_EQ(circle.phi(3.0, 0.8), std::atan(0.6 / 0.8));
            EXPECT_DOUBLE_EQ(circle.k_ratio(0.8, 0.4), 2.0);
            EXPECT_EQ(circle.c(), 0.0);
            EXPECT_EQ(Shape(ShapeKind::SPHERE, 0.1).c(), 0.1);
        }

        TEST(Shape, ValidateRejectsCameraBelowTheBall) {
            const Shape sphere{ShapeKind::SPHERE, 0.095};
            EXPECT_EQ(sphere.validate(1.0), "");
            EXPECT_NE(sphere.validate(0.15).find("diameter"), std::string::npos);
            EXPECT_NE(Shape(ShapeKind::SPHERE, -1.0).validate(1.0).find("radius"), std::string::npos);
        }

    }  // namespace
}  // namespace kestrel::visualmesh
