// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/ReferenceEngine.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace kestrel::visualmesh {
    namespace {

        // three points in a row (0 - 1 - 2) of a Ring6 neighbourhood; every other neighbour is the null node 3
        OnScreen three_points() {
            OnScreen p;
            p.slots   = 6;
            p.indices = {10, 11, 12};
            p.pixels  = {{{0.5F, 0.5F}}, {{1.5F, 0.5F}}, {{2.5F, 0.5F}}};
            p.neighbours.assign(4 * 6, 3);
            p.neighbours[0 * 6 + RIGHT] = 1;
            p.neighbours[1 * 6 + LEFT]  = 0;
            p.neighbours[1 * 6 + RIGHT] = 2;
            p.neighbours[2 * 6 + LEFT]  = 1;
            return p;
        }

        Model one_layer(int units, Activation act) {
            Model m;
            m.mesh = MeshSetParams{Shape{ShapeKind::SPHERE, 0.095}, 0.4, 0.6, 6.0, 0.25, 10.0, MeshModel::RING6};
            const char* names[] = {"a", "b", "c", "d", "e", "f"};
            for (int u = 0; u < units; ++u) {
                m.classes.push_back({names[u], {0, 0, 0}});
            }
            Layer l;
            l.inputs     = 3;
            l.units      = units;
            l.activation = act;
            l.weights.assign(21 * static_cast<std::size_t>(units), 0.0F);
            l.biases.assign(static_cast<std::size_t>(units), 0.0F);
            m.layers.push_back(l);
            return m;
        }

        // a 3x1 RGB image: red 0, 51, 102 (0, 0.2, 0.4), green 255, blue 0
        const uint8_t PIXELS[9] = {0, 255, 0, 51, 255, 0, 102, 255, 0};
        const ImageView IMAGE{PIXELS, 3, 1, 0, PixelFormat::RGB};

        TEST(ReferenceEngine, GatherOrderIsSelfThenSlotsAndNullReadsMinusOne) {
            // unit 0 = red of self, unit 1 = red of LEFT, unit 2 = red of RIGHT, unit 3 = green of FAR_LEFT + bias
            Model m                             = one_layer(4, Activation::IDENTITY);
            auto& w                             = m.layers[0].weights;
            w[(0 * 3 + 0) * 4 + 0]              = 1.0F;
            w[((1 + LEFT) * 3 + 0) * 4 + 1]     = 1.0F;
            w[((1 + RIGHT) * 3 + 0) * 4 + 2]    = 1.0F;
            w[((1 + FAR_LEFT) * 3 + 1) * 4 + 3] = 1.0F;
            m.layers[0].biases[3]               = 0.5F;
            ReferenceEngine engine(m);
            const std::vector<float>& out = engine.run(three_points(), IMAGE);
            ASSERT_EQ(out.size(), 16U);
            const float expected[4][4] = {{0.0F, -1.0F, 0.2F, -0.5F},
                                          {0.2F, 0.0F, 0.4F, -0.5F},
                                          {0.4F, 0.2F, -1.0F, -0.5F},
                                          {-1.0F, -1.0F, -1.0F, -0.5F}};  // the null node sees only itself
            for (int i = 0; i < 4; ++i) {
                for (int u = 0; u < 4; ++u) {
                    EXPECT_NEAR(out[i * 4 + u], expected[i][u], 1e-6F) << "point " << i << " unit " << u;
                }
            }
        }

        TEST(ReferenceEngine, ActivationsFollowTheirDefinitions) {
            float v[4] = {-2.0F, -0.1F, 0.0F, 1.5F};
            float r[4];
            std::copy(v, v + 4, r);
            activate(Activation::RELU, r, 4);
            EXPECT_EQ(r[0], 0.0F);
            EXPECT_EQ(r[3], 1.5F);
            std::copy(v, v + 4, r);
            activate(Activation::SELU, r, 4);
            EXPECT_NEAR(r[0], 1.0507009873554805 * 1.6732632423543772 * (std::exp(-2.0) - 1.0), 1e-6);
            EXPECT_NEAR(r[3], 1.0507009873554805 * 1.5, 1e-6);
            std::copy(v, v + 4, r);
            activate(Activation::TANH, r, 4);
            EXPECT_NEAR(r[1], std::tanh(-0.1), 1e-7);
            std::copy(v, v + 4, r);
            activate(Activation::SIGMOID, r, 4);
            EXPECT_NEAR(r[0], 1.0 / (1.0 + std::exp(2.0)), 1e-7);
            EXPECT_EQ(r[2], 0.5F);
            std::copy(v, v + 4, r);
            activate(Activation::SOFTMAX, r, 4);
            const double z = std::exp(-2.0) + std::exp(-0.1) + 1.0 + std::exp(1.5);
            EXPECT_NEAR(r[3], std::exp(1.5) / z, 1e-6);
            EXPECT_NEAR(r[0] + r[1] + r[2] + r[3], 1.0F, 1e-6F);
        }

        TEST(ReferenceEngine, RejectsMismatchedPointsAndImages) {
            ReferenceEngine engine(one_layer(2, Activation::SOFTMAX));
            OnScreen ring4 = three_points();
            ring4.slots    = 4;
            ring4.neighbours.resize(16);
            EXPECT_THROW(engine.run(ring4, IMAGE), std::invalid_argument);
            EXPECT_THROW(engine.run(three_points(), ImageView{}), std::invalid_argument);
            Model bad = one_layer(2, Activation::SOFTMAX);
            bad.layers[0].biases.clear();
            EXPECT_THROW(ReferenceEngine{bad}, ModelError);
        }

    }  // namespace
}  // namespace kestrel::visualmesh
