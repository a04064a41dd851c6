// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Lookup.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace kestrel::visualmesh {
    namespace {

        const Shape BALL{ShapeKind::SPHERE, 0.095};

        // camera pose from yaw, pitch (positive looks down) and roll, at height h
        Eigen::Matrix4d make_Hoc(double yaw, double pitch, double roll, double h) {
            Eigen::Matrix4d Hoc = Eigen::Matrix4d::Identity();
            const Eigen::Matrix3d R =
                (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                    .toRotationMatrix();
            Hoc.topLeftCorner<3, 3>() = R;
            Hoc(2, 3)                 = h;
            return Hoc;
        }

        Lens random_lens(std::mt19937& rng, Projection projection) {
            std::uniform_real_distribution<double> u(0.0, 1.0);
            Lens lens;
            lens.projection = projection;
            lens.width      = 160 + static_cast<int>(u(rng) * 1120);
            lens.height     = 120 + static_cast<int>(u(rng) * 900);
            if (projection == Projection::RECTILINEAR) {
                const double hfov = (40.0 + 80.0 * u(rng)) * std::numbers::pi / 180.0;
                lens              = rectilinear_lens(lens.width, lens.height, hfov);
                if (u(rng) < 0.3) {
                    lens.fov *= 0.6 + 0.4 * u(rng);  // a cut-off inside the image
                }
            } else {
                lens.focal_length = 0.15 * lens.width + 0.3 * lens.width * u(rng);
                lens.fov          = 1.2 + 2.4 * u(rng);
            }
            lens.centre = {(u(rng) - 0.5) * 60.0, (u(rng) - 0.5) * 60.0};
            if (u(rng) < 0.5) {
                const double w = lens.width;
                lens.k         = {(-0.2 + 0.3 * u(rng)) / (w * w), 0.05 * u(rng) / (w * w * w * w)};
            }
            return lens;
        }

        void expect_same(const OnScreen& a, const OnScreen& b, int case_id) {
            ASSERT_EQ(a.indices, b.indices) << "case " << case_id;
            ASSERT_EQ(a.pixels, b.pixels) << "case " << case_id;
            ASSERT_EQ(a.neighbours, b.neighbours) << "case " << case_id;
        }

        TEST(Lookup, TreeLookupEqualsBruteForceOnTenThousandRandomPoses) {
            std::vector<std::unique_ptr<Mesh>> meshes;
            for (double h : {0.35, 0.8, 1.2}) {
                meshes.push_back(std::make_unique<Mesh>(MeshParams{BALL, h, 3.0, 8.0, MeshModel::RING6}));
            }
            meshes.push_back(std::make_unique<Mesh>(MeshParams{BALL, 0.6, 3.0, 8.0, MeshModel::RING4}));
            std::mt19937 rng(20261212);
            std::uniform_real_distribution<double> u(0.0, 1.0);
            Lookup lookup;
            OnScreen fast;
            OnScreen brute;
            int64_t projected = 0, total = 0, points = 0, empty = 0;
            const Projection kinds[] = {Projection::RECTILINEAR, Projection::EQUIDISTANT, Projection::EQUISOLID};
            for (int c = 0; c < 10'000; ++c) {
                const Mesh& mesh = *meshes[c % meshes.size()];
                const Lens lens  = random_lens(rng, kinds[c % 3]);
                Eigen::Matrix4d Hoc;
                if (c % 10 == 0) {
                    // any orientation at all, including looking up
                    const Eigen::Quaterniond q(
                        Eigen::Vector4d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized());
                    Hoc                       = Eigen::Matrix4d::Identity();
                    Hoc.topLeftCorner<3, 3>() = q.toRotationMatrix();
                } else {
                    Hoc = make_Hoc(2.0 * std::numbers::pi * u(rng),
                                   (-30.0 + 130.0 * u(rng)) * std::numbers::pi / 180.0,
                                   (u(rng) - 0.5) * std::numbers::pi / 3.0,
                                   mesh.params().height);
                }
                lookup.brute_force(mesh, Hoc, lens, brute);
                lookup.lookup(mesh, Hoc, lens, fast);
                expect_same(brute, fast, c);
                // the leaves the tree selected contain every on-screen node (the "holes" guard)
                for (int32_t i : brute.indices) {
                    const auto& leaves = mesh.tree().leaves;
                    const auto it      = std::upper_bound(
                        leaves.begin(), leaves.end(), i, [](int32_t v, const auto& l) { return v < l[0]; });
                    ASSERT_EQ(lookup.selected_leaves()[static_cast<std::size_t>(it - leaves.begin() - 1)], 1);
                }
                projected += lookup.stats().rays_projected;
                total += mesh.size();
                points += brute.size();
                empty += brute.size() == 0 ? 1 : 0;
            }
            // the cases are not degenerate, and the tree culls most of the off-screen rays
            EXPECT_GT(points, 1'000'000);
            EXPECT_LT(empty, 2000);
            EXPECT_LT(projected, total / 2);
            EXPECT_GT(projected, points);
        }

        TEST(Lookup, NeighbourhoodIsCompactWithOneNullNode) {
            const Mesh mesh(MeshParams{BALL, 0.5, 6.0, 10.0, MeshModel::RING6});
            const Lens lens = rectilinear_lens(640, 480, std::numbers::pi / 2);
            Lookup lookup;
            OnScreen out;
            lookup.lookup(mesh, make_Hoc(0.3, 20.0 * std::numbers::pi / 180.0, 0.0, 0.5), lens, out);
            const int32_t n = out.size();
            ASSERT_GT(n, 1000);
            ASSERT_EQ(out.neighbours.size(), static_cast<std::size_t>(n + 1) * 6);
            int nulls = 0;
            for (int32_t i = 0; i < n; ++i) {
                const auto global = mesh.neighbours(out.indices[i]);
                for (int s = 0; s < 6; ++s) {
                    const int32_t j = out.neighbours[static_cast<std::size_t>(i) * 6 + s];
                    ASSERT_GE(j, 0);
                    ASSERT_LE(j, n);
                    if (j < n) {
                        EXPECT_EQ(out.indices[j], global[s]);
                    } else {
                        ++nulls;
                        // a null neighbour is off the mesh or off screen
                        EXPECT_TRUE(global[s] == mesh.size() ||
                                    !std::binary_search(out.indices.begin(), out.indices.end(), global[s]));
                    }
                }
                EXPECT_GE(out.pixels[i][0], 0.0F);
                EXPECT_LT(out.pixels[i][0], 640.0F);
            }
            EXPECT_GT(nulls, 0);
            for (int s = 0; s < 6; ++s) {
                EXPECT_EQ(out.neighbours[static_cast<std::size_t>(n) * 6 + s], n);
            }
        }

        TEST(Lookup, MeshFullyInsideTheImageHasNullsOnlyAtTheRim) {
            // looking straight down through a wide fisheye that sees the whole lower hemisphere
            const Mesh mesh(MeshParams{BALL, 0.5, 4.0, 6.0, MeshModel::RING6});
            Lens lens;
            lens.projection   = Projection::EQUIDISTANT;
            lens.width        = 1400;
            lens.height       = 1400;
            lens.focal_length = 400.0;
            lens.fov          = 3.2;
            Lookup lookup;
            OnScreen out;
            lookup.lookup(mesh, make_Hoc(0.0, std::numbers::pi / 2, 0.0, 0.5), lens, out);
            ASSERT_EQ(out.size(), mesh.size());
            const int32_t last_ring_begin = mesh.rings().back().begin;
            for (int32_t i = 0; i < out.size(); ++i) {
                for (int s = 0; s < 6; ++s) {
                    const bool null = out.neighbours[static_cast<std::size_t>(i) * 6 + s] == out.size();
                    EXPECT_EQ(null, out.indices[i] >= last_ring_begin && (s == FAR_LEFT || s == FAR_RIGHT));
                }
            }
        }

        TEST(Lookup, LookingAtTheSkySeesNothing) {
            const Mesh mesh(MeshParams{BALL, 0.5, 4.0, 6.0, MeshModel::RING6});
            Lookup lookup;
            OnScreen out;
            lookup.lookup(mesh, make_Hoc(0.0, -std::numbers::pi / 2, 0.0, 0.5), rectilinear_lens(640, 480, 1.5), out);
            EXPECT_EQ(out.size(), 0);
            EXPECT_EQ(out.neighbours.size(), 6U);
            EXPECT_EQ(lookup.stats().leaves_selected, 0);
            EXPECT_LT(lookup.stats().nodes_visited, 10);
        }

        TEST(Lookup, TreeWasteGrowsSubLinearlyWithMeshSize) {
            // the same camera on meshes of about 8k, 31k and 123k nodes. Every on-screen ray must be projected
            // anyway (its pixel is part of the output); the tree's waste is the rays it projects that turn out to be
            // off screen. Those lie in a band of leaves along the image border, so they grow like the square root of
            // the mesh size, not like the mesh
            const Lens lens           = rectilinear_lens(640, 480, std::numbers::pi / 2);
            const Eigen::Matrix4d Hoc = make_Hoc(0.0, 0.6, 0.0, 1.0);
            Lookup lookup;
            OnScreen out;
            std::vector<double> nodes, waste;
            for (double k : {3.0, 6.0, 12.0}) {
                const Mesh mesh(MeshParams{BALL, 1.0, k, 15.0, MeshModel::RING6});
                lookup.lookup(mesh, Hoc, lens, out);
                nodes.push_back(mesh.size());
                waste.push_back(lookup.stats().rays_projected - out.size());
            }
            for (int i = 1; i < 3; ++i) {
                EXPECT_LT(waste[i] / waste[i - 1], 0.75 * nodes[i] / nodes[i - 1]) << "step " << i;
            }
            // and it is small next to the mesh
            EXPECT_LT(waste.back(), 0.05 * nodes.back());
        }

        TEST(Lookup, RejectsAnInvalidLens) {
            const Mesh mesh(MeshParams{BALL, 0.5, 4.0, 6.0, MeshModel::RING6});
            Lookup lookup;
            OnScreen out;
            Lens bad = rectilinear_lens(640, 480, 1.5);
            bad.fov  = 4.0;
            EXPECT_THROW(lookup.lookup(mesh, make_Hoc(0, 0.3, 0, 0.5), bad, out), std::invalid_argument);
        }

    }  // namespace
}  // namespace kestrel::visualmesh
