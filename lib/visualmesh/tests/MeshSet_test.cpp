// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/MeshSet.hpp"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace kestrel::visualmesh {
    namespace {

        const Shape BALL{ShapeKind::SPHERE, 0.095};

        TEST(MeshSet, MultiHeightErrorBound) {
            const MeshSet set(MeshSetParams{BALL, 0.5, 1.0, 6.0, 0.25, 3.0, MeshModel::RING6});
            // NUbots' settings (heights 0.5 .. 1.0 m, k = 6, tolerance 0.25) give 15 meshes (reference §2.6)
            EXPECT_EQ(set.size(), 15U);
            std::mt19937 rng(42);
            std::uniform_real_distribution<double> uh(0.5, 1.0);
            for (int i = 0; i < 1000; ++i) {
                const double h    = uh(rng);
                const Mesh& mesh  = set.select(h);
                const double hsel = mesh.params().height;
                EXPECT_LE(std::abs(6.0 - 6.0 * BALL.k_ratio(hsel, h)), 0.25) << "h " << h << " selected " << hsel;
                // it is the nearest stored height
                for (double other : set.heights()) {
                    EXPECT_LE(std::abs(hsel - h), std::abs(other - h) + 1e-15);
                }
            }
        }

        TEST(MeshSet, ClampsOutsideTheRangeAndHandsOutStableReferences) {
            const MeshSet set(MeshSetParams{BALL, 0.5, 1.0, 6.0, 0.25, 3.0, MeshModel::RING6});
            EXPECT_EQ(set.select(0.1).params().height, 0.5);
            EXPECT_EQ(set.select(3.0).params().height, 1.0);
            // the same height gives the same object, never a copy
            EXPECT_EQ(&set.select(0.73), &set.select(0.73));
        }

        TEST(MeshSet, RejectsBadRange) {
            EXPECT_THROW(MeshSet(MeshSetParams{BALL, 1.0, 0.5, 6.0, 0.25, 3.0, MeshModel::RING6}),
                         std::invalid_argument);
            EXPECT_THROW(MeshSet(MeshSetParams{BALL, 0.5, 1.0, 6.0, 0.0, 3.0, MeshModel::RING6}),
                         std::invalid_argument);
        }

        TEST(MeshSet, TheMeshCountIsBoundedBeforeAnyMeshIsBuilt) {
            // a tiny max_error over a wide height range would ask for millions of meshes
            try {
                const MeshSet set(MeshSetParams{BALL, 0.05, 10.0, 6.0, 1e-9, 3.0, MeshModel::RING6});
                FAIL() << "built " << set.size() << " meshes";
            } catch (const std::invalid_argument& e) {
                EXPECT_NE(std::string(e.what()).find("needs more than 256 meshes"), std::string::npos) << e.what();
            }
        }

    }  // namespace
}  // namespace kestrel::visualmesh
