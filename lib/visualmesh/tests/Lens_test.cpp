// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Lens.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace kestrel::visualmesh {
    namespace {

        Lens make_lens(Projection projection) {
            Lens lens;
            lens.projection   = projection;
            lens.width        = 1280;
            lens.height       = 1024;
            lens.focal_length = projection == Projection::RECTILINEAR ? 868.0 : 420.0;
            lens.centre       = {12.5, -7.25};
            lens.fov          = projection == Projection::RECTILINEAR ? 1.67 : 3.0;
            return lens;
        }

        const Projection ALL[] = {Projection::RECTILINEAR, Projection::EQUIDISTANT, Projection::EQUISOLID};

        TEST(Lens, CentreConventionMapsOpticalAxisToHalfDimsMinusCentre) {
            for (Projection p : ALL) {
                const Lens lens = make_lens(p);
                const Pixel px  = project(lens, {1.0, 0.0, 0.0});
                EXPECT_EQ(px[0], 640.0 - 12.5);
                EXPECT_EQ(px[1], 512.0 + 7.25);
                const Ray back = unproject(lens, px);
                EXPECT_EQ(back[0], 1.0);
                EXPECT_EQ(back[1], 0.0);
                EXPECT_EQ(back[2], 0.0);
            }
        }

        TEST(Lens, CameraAxesMapToPixelAxes) {
            // y left and z up in the camera map to smaller pixel x and smaller pixel y
            for (Projection p : ALL) {
                const Lens lens   = make_lens(p);
                const Pixel axis  = optical_axis_pixel(lens);
                const Pixel left  = project(lens, {1.0, 0.1, 0.0});
                const Pixel above = project(lens, {1.0, 0.0, 0.1});
                EXPECT_LT(left[0], axis[0]);
                EXPECT_DOUBLE_EQ(left[1], axis[1]);
                EXPECT_LT(above[1], axis[1]);
                EXPECT_DOUBLE_EQ(above[0], axis[0]);
            }
        }

        TEST(Lens, RadialFunctionsMatchTheirDefinitions) {
            const double theta = 0.6;
            EXPECT_DOUBLE_EQ(ideal_radius(make_lens(Projection::RECTILINEAR), theta), 868.0 * std::tan(theta));
            EXPECT_DOUBLE_EQ(ideal_radius(make_lens(Projection::EQUIDISTANT), theta), 420.0 * theta);
            EXPECT_DOUBLE_EQ(ideal_radius(make_lens(Projection::EQUISOLID), theta), 840.0 * std::sin(0.3));
        }

        TEST(Lens, ProjectUnprojectRoundTripWithoutDistortion) {
            std::mt19937 rng(1234);
            for (Projection p : ALL) {
                const Lens lens = make_lens(p);
                std::uniform_real_distribution<double> ux(0.0, lens.width);
                std::uniform_real_distribution<double> uy(0.0, lens.height);
                for (int i = 0; i < 2000; ++i) {
                    const Pixel px   = {ux(rng), uy(rng)};
                    const Ray ray    = unproject(lens, px);
                    const Pixel back = project(lens, ray);
                    EXPECT_NEAR(back[0], px[0], 1e-9);
                    EXPECT_NEAR(back[1], px[1], 1e-9);
                    EXPECT_NEAR(std::hypot(ray[0], ray[1], ray[2]), 1.0, 1e-12);
                }
            }
        }

        TEST(Lens, ProjectUnprojectRoundTripInFloat) {
            // rays stored in float (as the mesh stores them) still land within 1e-4 px of where they came from at
            // moderate angles: float rays carry ~6e-8 rad, i.e. ~5e-5 px at f = 868 px
            std::mt19937 rng(99);
            for (Projection p : ALL) {
                const Lens lens = make_lens(p);
                std::uniform_real_distribution<double> ux(320.0, 960.0);
                std::uniform_real_distribution<double> uy(256.0, 768.0);
                for (int i = 0; i < 2000; ++i) {
                    const Pixel px   = {ux(rng), uy(rng)};
                    const Ray r      = unproject(lens, px);
                    const Ray rf     = {static_cast<float>(r[0]), static_cast<float>(r[1]), static_cast<float>(r[2])};
                    const Pixel back = project(lens, rf);
                    EXPECT_NEAR(back[0], px[0], 1e-4);
                    EXPECT_NEAR(back[1], px[1], 1e-4);
                }
            }
        }

        TEST(Lens, DistortionInverseSeriesIsAccurateOverTheImageCircle) {
            // NUbots-typical normalised distortion (k1 ~ -0.2 .. 0.1, k2 ~ 0 .. 0.05 in width units) for a fisheye
            std::mt19937 rng(7);
            for (Projection p : {Projection::EQUIDISTANT, Projection::EQUISOLID}) {
                for (auto [k1n, k2n] : {std::pair{-0.2, 0.05}, std::pair{0.1, 0.0}, std::pair{-0.05, 0.02}}) {
                    const Lens lens = lens_from_normalised(p, 1280, 1024, 0.33, {0.0, 0.0}, {k1n, k2n}, 3.0);
                    // image circle radius (px) the series is claimed good for: half the image height
                    std::uniform_real_distribution<double> ur(0.0, 0.5 * lens.height);
                    std::uniform_real_distribution<double> ua(0.0, 2.0 * std::numbers::pi);
                    double worst = 0.0;
                    for (int i = 0; i < 2000; ++i) {
                        const double r   = ur(rng);
                        const double a   = ua(rng);
                        const Pixel px   = {640.0 + r * std::cos(a), 512.0 + r * std::sin(a)};
                        const Pixel back = project(lens, unproject(lens, px));
                        worst            = std::max(worst, std::hypot(back[0] - px[0], back[1] - px[1]));
                    }
                    EXPECT_LT(worst, 0.5) << "k1n " << k1n << " k2n " << k2n;
                }
            }
        }

        TEST(Lens, DistortionSeriesBreaksDownFarOutAsDocumented) {
            // the 4-term series is a truncation: the radial round-trip error passes 0.5 px at a distorted radius of
            // 0.742 W for k1n = -0.2, k2n = 0.05 (docs/visualmesh.md), and stays below it inside
            const Lens lens = lens_from_normalised(Projection::EQUISOLID, 1280, 1024, 0.33, {0, 0}, {-0.2, 0.05}, 3.0);
            const double near = 0.73 * 1280.0;
            const double far  = 0.76 * 1280.0;
            EXPECT_LT(std::abs(distort_radius(lens, undistort_radius(lens, near)) - near), 0.5);
            EXPECT_GT(std::abs(distort_radius(lens, undistort_radius(lens, far)) - far), 0.5);
        }

        TEST(Lens, NormalisedAdapterMatchesHandConvertedPixels) {
            const Lens a =
                lens_from_normalised(Projection::EQUISOLID, 1280, 1024, 0.33, {0.01, -0.02}, {-0.2, 0.05}, 3.0);
            Lens b;
            b.projection   = Projection::EQUISOLID;
            b.width        = 1280;
            b.height       = 1024;
            b.focal_length = 0.33 * 1280;
            b.centre       = {12.8, -25.6};
            b.k            = {-0.2 / (1280.0 * 1280.0), 0.05 / std::pow(1280.0, 4)};
            b.fov          = 3.0;
            for (const Ray& r : {Ray{1.0, 0.2, -0.3}, Ray{0.5, -0.4, 0.1}, Ray{0.9, 0.0, 0.3}}) {
                const Pixel pa = project(a, r);
                const Pixel pb = project(b, r);
                EXPECT_NEAR(pa[0], pb[0], 1e-9);
                EXPECT_NEAR(pa[1], pb[1], 1e-9);
            }
        }

        TEST(Lens, FovAndImageBoundsCutOff) {
            const Lens lens = rectilinear_lens(640, 480, std::numbers::pi / 2);
            EXPECT_DOUBLE_EQ(lens.focal_length, 320.0);
            // the image corner ray is exactly at half the diagonal fov
            const Ray corner = unproject(lens, {0.0, 0.0});
            EXPECT_NEAR(std::acos(corner[0]), 0.5 * lens.fov, 1e-12);
            // behind the camera and beyond the edges are not visible
            EXPECT_FALSE(project_visible(lens, {-1.0, 0.0, 0.0}).has_value());
            EXPECT_FALSE(project_visible(lens, {1.0, 1.01, 0.0}).has_value());  // just past the left edge (45 deg)
            EXPECT_TRUE(project_visible(lens, {1.0, 0.99, 0.0}).has_value());
            EXPECT_FALSE(project_visible(lens, {1.0, 0.0, 0.76}).has_value());  // past the top edge (240/320)
            EXPECT_TRUE(project_visible(lens, {1.0, 0.0, 0.74}).has_value());
            // the right and bottom borders are excluded, the left and top included
            EXPECT_TRUE(on_image(lens, {0.0, 0.0}));
            EXPECT_FALSE(on_image(lens, {640.0, 10.0}));
            EXPECT_FALSE(on_image(lens, {10.0, 480.0}));
            // a fisheye cuts at its image circle
            Lens fish = make_lens(Projection::EQUISOLID);
            fish.fov  = 2.0;
            EXPECT_TRUE(in_fov(fish, {std::cos(0.99), std::sin(0.99), 0.0}));
            EXPECT_FALSE(in_fov(fish, {std::cos(1.01), std::sin(1.01), 0.0}));
        }

        TEST(Lens, ValidateNamesTheProblem) {
            EXPECT_EQ(validate(rectilinear_lens(640, 480, 1.5)), "");
            Lens bad = rectilinear_lens(640, 480, 1.5);
            bad.fov  = 3.5;
            EXPECT_NE(validate(bad).find("fov"), std::string::npos);
            bad              = rectilinear_lens(640, 480, 1.5);
            bad.focal_length = -1.0;
            EXPECT_NE(validate(bad).find("focal_length"), std::string::npos);
            bad       = rectilinear_lens(640, 480, 1.5);
            bad.width = 0;
            EXPECT_NE(validate(bad).find("width"), std::string::npos);
        }

    }  // namespace
}  // namespace kestrel::visualmesh
