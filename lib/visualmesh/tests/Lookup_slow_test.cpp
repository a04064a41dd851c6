// SPDX-License-Identifier: MIT
// The lookup equality property on full-size meshes (70k-130k nodes): slow, labelled 'slow'.
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "kestrel/visualmesh/Lookup.hpp"

namespace kestrel::visualmesh {
    namespace {

        TEST(LookupSlow, TreeEqualsBruteForceOnFullSizeMeshes) {
            const Shape ball{ShapeKind::SPHERE, 0.095};
            const Mesh meshes[] = {Mesh(MeshParams{ball, 1.0, 6.0, 15.0, MeshModel::RING6}),
                                   Mesh(MeshParams{ball, 0.5, 8.0, 20.0, MeshModel::RING6})};
            std::mt19937 rng(777);
            std::uniform_real_distribution<double> u(0.0, 1.0);
            Lookup lookup;
            OnScreen fast, brute;
            for (int c = 0; c < 2000; ++c) {
                const Mesh& mesh = meshes[c % 2];
                Lens lens;
                switch (c % 3) {
                    case 0:
                        lens = rectilinear_lens(1280, 1024, 1.0 + 1.0 * u(rng));
                        break;
                    case 1:
                        lens.projection   = Projection::EQUISOLID;
                        lens.width        = 1280;
                        lens.height       = 1024;
                        lens.focal_length = 420.0;
                        lens.fov          = 1.8 + 1.4 * u(rng);
                        break;
                    default:
                        lens.projection   = Projection::EQUIDISTANT;
                        lens.width        = 1280;
                        lens.height       = 1024;
                        lens.focal_length = 400.0;
                        lens.fov          = 1.8 + 1.4 * u(rng);
                        lens.k            = {-0.1 / (1280.0 * 1280.0), 0.02 / std::pow(1280.0, 4)};
                }
                lens.centre               = {(u(rng) - 0.5) * 40.0, (u(rng) - 0.5) * 40.0};
                Eigen::Matrix4d Hoc       = Eigen::Matrix4d::Identity();
                Hoc.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(6.3 * u(rng), Eigen::Vector3d::UnitZ()) *
                                             Eigen::AngleAxisd(-0.5 + 2.2 * u(rng), Eigen::Vector3d::UnitY()) *
                                             Eigen::AngleAxisd(u(rng) - 0.5, Eigen::Vector3d::UnitX()))
                                                .toRotationMatrix();
                lookup.brute_force(mesh, Hoc, lens, brute);
                lookup.lookup(mesh, Hoc, lens, fast);
                ASSERT_EQ(brute.indices, fast.indices) << "case " << c;
                ASSERT_EQ(brute.pixels, fast.pixels) << "case " << c;
                ASSERT_EQ(brute.neighbours, fast.neighbours) << "case " << c;
            }
        }

    }  // namespace
}  // namespace kestrel::visualmesh
