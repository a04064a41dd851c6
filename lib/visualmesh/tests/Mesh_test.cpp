// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

namespace kestrel::visualmesh {
    namespace {

        using Vec3 = std::array<double, 3>;

        const Shape BALL{ShapeKind::SPHERE, 0.095};

        Vec3 ray(const Mesh& mesh, int32_t i) {
            const auto& r = mesh.rays()[i];
            return {r[0], r[1], r[2]};
        }

        double dot(const Vec3& a, const Vec3& b) {
            return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        }

        double azimuth(const Vec3& v) {
            return std::atan2(v[1], v[0]);
        }

        // index of the ring that holds node i
        int ring_of(const Mesh& mesh, int32_t i) {
            const auto& rings = mesh.rings();
            auto it =
                std::upper_bound(rings.begin(), rings.end(), i, [](int32_t v, const Ring& r) { return v < r.begin; });
            return static_cast<int>(it - rings.begin()) - 1;
        }

        TEST(Mesh, RingCountsMatchIndependentTable) {
            // generated independently (python, closed forms of reference §2.2 and the stop rule h tan(phi) < D)
            const Mesh mesh(MeshParams{BALL, 1.0, 6.0, 15.0, MeshModel::RING6});
            const int expected_first[] = {8, 10, 12, 23, 30, 37, 44, 50, 57, 64, 71, 78};
            ASSERT_GT(mesh.rings().size(), 13U);
            for (int i = 0; i < 12; ++i) {
                EXPECT_EQ(mesh.rings()[i + 1].size, expected_first[i]) << "ring " << i + 1;
            }
            EXPECT_EQ(mesh.rings().size(), 97U);
            EXPECT_EQ(mesh.size(), 70753);
            // the sizes table of reference §2.7 (rings include the origin)
            const struct {
                double h, k, d;
                std::size_t rings;
                int32_t nodes;
            } table[] = {
                {0.5, 6, 15, 52, 29514}, {1.2, 6, 15, 113, 89190}, {1.0, 4, 15, 65, 31746}, {0.5, 6, 20, 56, 40968}};
            for (const auto& row : table) {
                const Mesh m(MeshParams{BALL, row.h, row.k, row.d, MeshModel::RING6});
                EXPECT_EQ(m.rings().size(), row.rings) << "h " << row.h << " k " << row.k;
                EXPECT_EQ(m.size(), row.nodes) << "h " << row.h << " k " << row.k;
            }
        }

        TEST(Mesh, RingSizesFollowTheFormulaAndStopAtMaxDistance) {
            const double h = 0.8;
            const double k = 5.0;
            const double d = 10.0;
            const Mesh mesh(MeshParams{BALL, h, k, d, MeshModel::RING6});
            const auto& rings = mesh.rings();
            for (std::size_t i = 1; i < rings.size(); ++i) {
                const double n = static_cast<double>(i) / k;
                EXPECT_EQ(rings[i].size,
                          static_cast<int32_t>(std::ceil(k * 2.0 * std::numbers::pi / BALL.delta_theta(n, h))));
                EXPECT_LT(h * std::tan(BALL.phi(n, h)), d);
                EXPECT_EQ(rings[i].begin, rings[i - 1].begin + rings[i - 1].size);
            }
            EXPECT_GE(h * std::tan(BALL.phi(static_cast<double>(rings.size()) / k, h)), d);
        }

        TEST(Mesh, ConstantSampleDensity) {
            // rays inside the visual disc of a ball anywhere on the field: within 20 % of pi k^2 / 4 (measured 26..31)
            for (double h : {0.5, 1.0}) {
                const double k = 6.0;
                const Mesh mesh(MeshParams{BALL, h, k, 20.0, MeshModel::RING6});
                const double expected = std::numbers::pi * k * k / 4.0;
                for (double range : {0.3, 0.7, 1.5, 3.0, 6.0, 10.0, 14.0}) {
                    for (double a : {0.0, 0.4, 1.3, 2.9, 4.4, 5.8}) {
                        const Vec3 centre{range * std::cos(a), range * std::sin(a), BALL.radius - h};
                        const double dist = std::sqrt(dot(centre, centre));
                        const Vec3 u{centre[0] / dist, centre[1] / dist, centre[2] / dist};
                        const double cos_disc = std::cos(std::asin(BALL.radius / dist));
                        int count             = 0;
                        for (int32_t i = 0; i < mesh.size(); ++i) {
                            count += dot(ray(mesh, i), u) >= cos_disc ? 1 : 0;
                        }
                        EXPECT_GE(count, 0.8 * expected) << "h " << h << " range " << range << " azimuth " << a;
                        EXPECT_LE(count, 1.2 * expected) << "h " << h << " range " << range << " azimuth " << a;
                    }
                }
            }
        }

        TEST(Mesh, GraphIntegrity) {
            for (MeshModel model : {MeshModel::RING6, MeshModel::RING4}) {
                const Mesh mesh(MeshParams{BALL, 1.0, 6.0, 15.0, model});
                const int32_t n = mesh.size();
                const int slots = mesh.slots();
                int64_t links = 0, reciprocal = 0;
                for (int32_t i = 0; i < n; ++i) {
                    for (int32_t j : mesh.neighbours(i)) {
                        ASSERT_GE(j, 0);
                        ASSERT_LE(j, n);
                        ASSERT_NE(j, i) << "self link at " << i;
                        if (j == n) {
                            continue;
                        }
                        ++links;
                        const auto back = mesh.neighbours(j);
                        reciprocal += std::find(back.begin(), back.end(), i) != back.end() ? 1 : 0;
                    }
                }
                // the origin has distinct neighbours on the first ring
                const auto origin = mesh.neighbours(0);
                EXPECT_EQ(std::set<int32_t>(origin.begin(), origin.end()).size(), static_cast<std::size_t>(slots));
                for (int32_t j : origin) {
                    EXPECT_EQ(ring_of(mesh, j), 1);
                }
                // measured: 0.9876 (ring6) and 0.9907 (ring4) of the links are reciprocal; lock it in
                const double fraction = static_cast<double>(reciprocal) / static_cast<double>(links);
                EXPECT_GT(fraction, model == MeshModel::RING6 ? 0.985 : 0.99) << "reciprocal fraction " << fraction;
                // only the last ring points off the mesh, and only outwards
                for (int32_t i = 0; i < n; ++i) {
                    const bool last = ring_of(mesh, i) == static_cast<int>(mesh.rings().size()) - 1;
                    for (int s = 0; s < slots; ++s) {
                        const bool outward = model == MeshModel::RING6 ? (s == FAR_LEFT || s == FAR_RIGHT) : s == FAR4;
                        EXPECT_EQ(mesh.neighbours(i)[s] == n, last && outward) << "node " << i << " slot " << s;
                    }
                }
            }
        }

        TEST(Mesh, SlotsPointInTheirNamedDirections) {
            const Mesh mesh(MeshParams{BALL, 1.0, 6.0, 15.0, MeshModel::RING6});
            const int32_t n = mesh.size();
            for (int32_t i = 1; i < n; ++i) {
                const auto nb  = mesh.neighbours(i);
                const int ring = ring_of(mesh, i);
                const Vec3 u   = ray(mesh, i);
                // far slots are on the next ring (larger inclination), near slots on the previous one
                for (int s : {FAR_LEFT, FAR_RIGHT}) {
                    if (nb[s] != n) {
                        EXPECT_EQ(ring_of(mesh, nb[s]), ring + 1);
                        EXPECT_GT(ray(mesh, nb[s])[2], u[2]);
                    }
                }
                for (int s : {NEAR_LEFT, NEAR_RIGHT}) {
                    EXPECT_EQ(ring_of(mesh, nb[s]), ring - 1);
                    EXPECT_LT(ray(mesh, nb[s])[2], u[2]);
                }
                EXPECT_EQ(ring_of(mesh, nb[LEFT]), ring);
                EXPECT_EQ(ring_of(mesh, nb[RIGHT]), ring);
                // left has the smaller azimuth, right the larger (angles wrapped around this node's)
                const auto rel = [&](int32_t j) {
                    return std::remainder(azimuth(ray(mesh, j)) - azimuth(u), 2.0 * std::numbers::pi);
                };
                EXPECT_LT(rel(nb[LEFT]), 0.0);
                EXPECT_GT(rel(nb[RIGHT]), 0.0);
                if (ring > 1) {
                    EXPECT_LE(rel(nb[NEAR_LEFT]), 1e-6);
                    EXPECT_GT(rel(nb[NEAR_RIGHT]), 0.0);
                }
                if (nb[FAR_LEFT] != n) {
                    EXPECT_LE(rel(nb[FAR_LEFT]), 1e-6);
                    EXPECT_GT(rel(nb[FAR_RIGHT]), 0.0);
                }
            }
        }

        TEST(Mesh, NeighbourSpacingIsAboutOneObjectOverK) {
            // spacing in object units: k * angle(u, v) / angular diameter of a ball centred on u's ground point
            const double h = 1.0;
            const double k = 6.0;
            const Mesh mesh(MeshParams{BALL, h, k, 15.0, MeshModel::RING6});
            for (int s = 0; s < 6; ++s) {
                double sum = 0.0, sum2 = 0.0;
                int count = 0;
                for (int32_t i = 1 + mesh.rings()[1].size + mesh.rings()[2].size; i < mesh.size(); ++i) {
                    const int32_t j = mesh.neighbours(i)[s];
                    if (j == mesh.size()) {
                        continue;
                    }
                    const Vec3 u        = ray(mesh, i);
                    const double dist   = (h - BALL.radius) / -u[2];
                    const double object = 2.0 * std::asin(BALL.radius / dist);
                    const double value  = k * std::acos(std::min(1.0, dot(u, ray(mesh, j)))) / object;
                    sum += value;
                    sum2 += value * value;
                    ++count;
                }
                const double mean = sum / count;
                const double sd   = std::sqrt(sum2 / count - mean * mean);
                // measured: left/right 1.000 (sd 0.008); the four diagonal slots 1.13..1.18 (sd 0.12..0.13), as a
                // hexagon's diagonal neighbours sit a little further out than its ring neighbours
                if (s == LEFT || s == RIGHT) {
                    EXPECT_NEAR(mean, 1.0, 0.02) << "slot " << s;
                    EXPECT_LT(sd, 0.03) << "slot " << s;
                } else {
                    EXPECT_GT(mean, 1.05) << "slot " << s;
                    EXPECT_LT(mean, 1.25) << "slot " << s;
                    EXPECT_LT(sd, 0.2) << "slot " << s;
                }
            }
        }

        TEST(Mesh, NeighboursGoRoundClockwiseAboutSixtyDegreesApart) {
            // direction of each slot in the tangent plane at the node: 0 = +azimuth (right), 90 = outward (far)
            const Mesh mesh(MeshParams{BALL, 1.0, 6.0, 15.0, MeshModel::RING6});
            double sum[6] = {0, 0, 0, 0, 0, 0};
            int count     = 0;
            for (int32_t i = mesh.rings()[4].begin; i < mesh.rings().back().begin; ++i) {
                const Vec3 u   = ray(mesh, i);
                const double a = azimuth(u);
                const Vec3 e_theta{-std::sin(a), std::cos(a), 0.0};
                // outward: the component of the azimuthal plane's radial direction orthogonal to u
                const Vec3 radial{std::cos(a), std::sin(a), 0.0};
                const double along = dot(radial, u);
                Vec3 e_phi{radial[0] - along * u[0], radial[1] - along * u[1], radial[2] - along * u[2]};
                const double norm = std::sqrt(dot(e_phi, e_phi));
                for (double& v : e_phi) {
                    v /= norm;
                }
                for (int s = 0; s < 6; ++s) {
                    const Vec3 v = ray(mesh, mesh.neighbours(i)[s]);
                    double deg   = std::atan2(dot(v, e_phi), dot(v, e_theta)) * 180.0 / std::numbers::pi;
                    if (s == LEFT && deg < 0.0) {
                        deg += 360.0;  // keep LEFT at +180 rather than -180
                    }
                    sum[s] += deg;
                }
                ++count;
            }
            // measured: LEFT 180.1, FAR_LEFT 114.7, FAR_RIGHT 65.2, RIGHT -0.1, NEAR_RIGHT -64.5, NEAR_LEFT -115.3
            const double expected[6] = {180.0, 120.0, 60.0, 0.0, -60.0, -120.0};
            for (int s = 0; s < 6; ++s) {
                EXPECT_NEAR(sum[s] / count, expected[s], 10.0) << "slot " << s;
            }
        }

        TEST(Mesh, BuildIsDeterministic) {
            const Mesh a(MeshParams{BALL, 0.7, 5.0, 12.0, MeshModel::RING6});
            const Mesh b(MeshParams{BALL, 0.7, 5.0, 12.0, MeshModel::RING6});
            ASSERT_EQ(a.size(), b.size());
            EXPECT_TRUE(a.rays() == b.rays());
            EXPECT_TRUE(a.neighbour_table() == b.neighbour_table());
            ASSERT_EQ(a.tree().nodes.size(), b.tree().nodes.size());
            for (std::size_t i = 0; i < a.tree().nodes.size(); ++i) {
                EXPECT_EQ(a.tree().nodes[i].axis, b.tree().nodes[i].axis);
                EXPECT_EQ(a.tree().nodes[i].leaf, b.tree().nodes[i].leaf);
            }
        }

        TEST(Mesh, TreeConesContainTheirRays) {
            const Mesh mesh(MeshParams{BALL, 0.7, 5.0, 12.0, MeshModel::RING6});
            const LookupTree& tree = mesh.tree();
            // every cone holds every ray of its subtree; every leaf appears once
            std::vector<int> leaf_seen(tree.leaves.size(), 0);
            std::vector<int32_t> stack;
            for (const ConeNode& node : tree.nodes) {
                if (node.leaf >= 0) {
                    ++leaf_seen[node.leaf];
                }
                stack.assign(1, static_cast<int32_t>(&node - tree.nodes.data()));
                while (!stack.empty()) {
                    const ConeNode& sub = tree.nodes[stack.back()];
                    stack.pop_back();
                    if (sub.leaf < 0) {
                        stack.push_back(sub.children[0]);
                        stack.push_back(sub.children[1]);
                        continue;
                    }
                    for (int32_t i = tree.leaves[sub.leaf][0]; i < tree.leaves[sub.leaf][1]; ++i) {
                        ASSERT_LE(std::acos(std::min(1.0, dot(node.axis, ray(mesh, i)))), node.half_angle);
                    }
                }
            }
            for (int seen : leaf_seen) {
                EXPECT_EQ(seen, 1);
            }
            EXPECT_EQ(tree.leaves.front()[0], 0);
            EXPECT_EQ(tree.leaves.back()[1], mesh.size());
        }

        TEST(Mesh, RejectsBadParameters) {
            EXPECT_THROW(Mesh(MeshParams{BALL, 0.1, 6.0, 15.0, MeshModel::RING6}), std::invalid_argument);
            EXPECT_THROW(Mesh(MeshParams{BALL, 1.0, 0.0, 15.0, MeshModel::RING6}), std::invalid_argument);
            EXPECT_THROW(Mesh(MeshParams{BALL, 1.0, 6.0, -1.0, MeshModel::RING6}), std::invalid_argument);
            try {
                Mesh(MeshParams{BALL, 1.0, 6.0, -1.0, MeshModel::RING6});
            } catch (const std::invalid_argument& e) {
                EXPECT_NE(std::string(e.what()).find("max_distance"), std::string::npos);
            }
        }

    }  // namespace
}  // namespace kestrel::visualmesh
