// SPDX-License-Identifier: MIT
#include "kestrel/walk/WalkGenerator.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/math/Rotation.hpp"
#include "kestrel/walk/VelocityLimiter.hpp"

// count heap allocations so a test can prove that the control tick does not allocate; the replacement pairs
// malloc with free on purpose, which GCC cannot see through once operator delete is inlined
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
    std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t n) {
    ++g_allocations;
    if (void* p = std::malloc(n == 0 ? 1 : n)) {
        return p;
    }
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace kestrel::walk {
    namespace {

        constexpr double DT = 0.01;

        /// Follows the engine in a world frame: the planted foot's world pose, moved on every support switch.
        struct WorldTracker {
            Eigen::Isometry3d Hwp = Eigen::Isometry3d::Identity();
            std::uint64_t steps   = 0;
            std::vector<Eigen::Isometry3d> landings;  ///< Hp_old p_new at every switch

            void follow(const WalkGenerator& g) {
                if (g.step_count() != steps) {
                    // right after a switch t = 0 and the swing start pose is the old planted foot in the new frame
                    const Eigen::Isometry3d Hnew_old = g.Hps();
                    landings.push_back(Hnew_old.inverse());
                    Hwp   = Hwp * Hnew_old.inverse();
                    steps = g.step_count();
                }
            }
            [[nodiscard]] Eigen::Isometry3d Hwt(const WalkGenerator& g) const { return Hwp * g.Hpt(); }
            [[nodiscard]] Eigen::Isometry3d Hwf(const WalkGenerator& g, Side s) const {
                return Hwt(g) * g.foot_pose(s);
            }
        };

        TEST(WalkGenerator, ParksWithFeetAtStepWidthUnderTheTorso) {
            const WalkGenerator g;
            EXPECT_EQ(g.state(), WalkState::STOPPED);
            EXPECT_EQ(g.phase(), Phase::LEFT);
            const Eigen::Isometry3d Hpt = g.Hpt();
            EXPECT_TRUE(Hpt.translation().isApprox(Eigen::Vector3d(0.01, -0.135, 0.44), 1e-12));
            EXPECT_NEAR(math::rotation_to_rpy(Hpt.linear()).y(), g.config().torso.pitch, 1e-12);
            EXPECT_TRUE(g.Hps().translation().isApprox(Eigen::Vector3d(0.0, -0.27, 0.0), 1e-12));
            // mirror-symmetric in the torso frame
            const Eigen::Vector3d l = g.foot_pose(Side::LEFT).translation();
            const Eigen::Vector3d r = g.foot_pose(Side::RIGHT).translation();
            EXPECT_NEAR(l.y(), -r.y(), 1e-12);
            EXPECT_NEAR(l.x(), r.x(), 1e-12);
            EXPECT_NEAR(l.z(), r.z(), 1e-12);
        }

        TEST(WalkGenerator, ZeroCommandFromRestNeverLiftsAFoot) {
            WalkGenerator g;
            const Eigen::Isometry3d l0 = g.foot_pose(Side::LEFT);
            for (int i = 0; i < 300; ++i) {
                g.update(DT, Eigen::Vector3d::Zero());
                ASSERT_EQ(g.state(), WalkState::STOPPED);
                ASSERT_NEAR(g.Hps().translation().z(), 0.0, 1e-15);
                ASSERT_TRUE(g.foot_pose(Side::LEFT).isApprox(l0, 1e-12));
            }
            EXPECT_EQ(g.step_count(), 0U);
        }

        TEST(WalkGenerator, CommandPulseRunsTheWholeStateSequence) {
            WalkGenerator g;
            std::vector<WalkState> seen{g.state()};
            auto run = [&](double seconds, const Eigen::Vector3d& v) {
                for (int i = 0; i < static_cast<int>(std::lround(seconds / DT)); ++i) {
                    g.update(DT, v);
                    if (g.state() != seen.back()) {
                        seen.push_back(g.state());
                    }
                }
            };
            run(0.5, Eigen::Vector3d::Zero());
            run(2.0, {0.2, 0.0, 0.0});
            run(2.0, Eigen::Vector3d::Zero());
            const std::vector<WalkState> expected{
                WalkState::STOPPED, WalkState::STARTING, WalkState::WALKING, WalkState::STOPPING, WalkState::STOPPED};
            EXPECT_EQ(seen, expected);
            EXPECT_GT(g.step_count(), 3U);
        }

        TEST(WalkGenerator, SwitchesFeetExactlyEveryPeriod) {
            WalkGenerator g;
            const int ticks_per_step = static_cast<int>(std::lround(g.config().period / DT));
            std::vector<int> switch_ticks;
            std::vector<Phase> phases;
            std::uint64_t steps = 0;
            for (int i = 0; i < 1000; ++i) {
                g.update(DT, {0.2, 0.0, 0.1});
                if (g.step_count() != steps) {
                    steps = g.step_count();
                    switch_ticks.push_back(i);
                    phases.push_back(g.phase());
                }
            }
            ASSERT_GT(switch_ticks.size(), 20U);
            for (std::size_t k = 1; k < switch_ticks.size(); ++k) {
                EXPECT_EQ(switch_ticks[k] - switch_ticks[k - 1], ticks_per_step) << k;
                EXPECT_NE(phases[k], phases[k - 1]);
            }
        }

        TEST(WalkGenerator, SwingFootRisesToApexAndLandsSoftly) {
            WalkGenerator g;
            const double dt   = 0.004;  // divides both the period and the apex time
            const auto& c     = g.config();
            const int apex_k  = static_cast<int>(std::lround(c.step.apex_ratio * c.period / dt));
            const int total_k = static_cast<int>(std::lround(c.period / dt));
            int apex_checks   = 0;
            int landings      = 0;
            for (int i = 0; i < 2000; ++i) {
                const std::uint64_t before = g.step_count();
                g.update(dt, {0.25, 0.05, 0.2});
                ASSERT_GE(g.Hps().translation().z(), -1e-12) << "swing foot below the ground at tick " << i;
                if (g.swinging()) {
                    const int k = static_cast<int>(std::lround(g.time() / dt));
                    if (k == apex_k) {
                        EXPECT_NEAR(g.Hps().translation().z(), c.step.height, 1e-9);
                        ++apex_checks;
                    }
                    if (k == total_k) {
                        ++landings;  // only possible if the step is held; with clock switching never reached
                    }
                }
                if (g.step_count() != before) {
                    // the new planted foot is the one that just landed: at rest, on the ground
                    EXPECT_NEAR(g.Hps().translation().z(), 0.0, 1e-12);  // the old planted foot, in the new frame
                }
            }
            EXPECT_GT(apex_checks, 10);
            EXPECT_EQ(landings, 0);
        }

        TEST(WalkGenerator, LandsWithZeroVelocity) {
            WalkGenerator g;
            const double dt = 0.001;
            int checked     = 0;
            for (int i = 0; i < 5000; ++i) {
                g.update(dt, {0.3, 0.0, 0.0});
                if (g.state() == WalkState::WALKING && g.time() > g.config().period - 1.5 * dt) {
                    // last millisecond before the switch: the foot has all but stopped (v ~ (T - t)^2)
                    EXPECT_LT(g.swing_velocity().norm(), 1e-3);
                    ++checked;
                }
            }
            EXPECT_GT(checked, 10);
        }

        TEST(WalkGenerator, StepDisplacementIsTheClampedCommandTimesThePeriod) {
            for (const Eigen::Vector3d& v : {Eigen::Vector3d(0.2, 0.0, 0.0),
                                             Eigen::Vector3d(-0.2, 0.0, 0.0),
                                             Eigen::Vector3d(0.0, 0.1, 0.0),
                                             Eigen::Vector3d(0.1, -0.05, 0.3),
                                             Eigen::Vector3d(5.0, -5.0, 9.0)}) {
                WalkGenerator g;
                WorldTracker world;
                for (int i = 0; i < 400; ++i) {
                    g.update(DT, v);
                    world.follow(g);
                }
                const auto& c           = g.config();
                const Eigen::Vector3d s = (v * c.period).cwiseMax(-c.step.limits).cwiseMin(c.step.limits);
                ASSERT_GT(world.landings.size(), 5U);
                EXPECT_TRUE(g.step().isApprox(s, 1e-12)) << v.transpose();
                // every landing after the first has the full displacement relative to the old planted foot
                for (std::size_t k = 1; k < world.landings.size(); ++k) {
                    const Eigen::Isometry3d& H = world.landings[k];
                    EXPECT_NEAR(H.translation().x(), s.x(), 1e-9) << v.transpose() << " landing " << k;
                    EXPECT_NEAR(std::abs(H.translation().y() - s.y()), c.step.width, 1e-9)
                        << v.transpose() << " landing " << k;
                    EXPECT_NEAR(H.translation().z(), 0.0, 1e-12);
                    EXPECT_NEAR(math::yaw_of(H.linear()), s.z(), 1e-9);
                }
            }
        }

        TEST(WalkGenerator, FootTargetsAndWorldPosesAreContinuous) {
            WalkGenerator g;
            VelocityLimiter limiter(g.config().acceleration);  // the engine expects a slew-limited command
            WorldTracker world;
            Eigen::Isometry3d prev_l  = g.foot_pose(Side::LEFT);
            Eigen::Isometry3d prev_r  = g.foot_pose(Side::RIGHT);
            Eigen::Isometry3d prev_wl = world.Hwf(g, Side::LEFT);
            Eigen::Isometry3d prev_wr = world.Hwf(g, Side::RIGHT);
            Eigen::Isometry3d prev_wt = world.Hwt(g);
            const std::vector<std::pair<double, Eigen::Vector3d>> profile{{1.0, {0, 0, 0}},
                                                                          {3.0, {0.3, 0.0, 0.0}},
                                                                          {2.0, {0.1, 0.1, -0.5}},
                                                                          {0.15, {0, 0, 0}},
                                                                          {0.2, {0.0, -0.1, 0.0}},
                                                                          {2.0, {0, 0, 0}},
                                                                          {0.1, {0.1, 0, 0}},
                                                                          {3.0, {0, 0, 0}}};
            for (const auto& [seconds, v] : profile) {
                for (int i = 0; i < static_cast<int>(std::lround(seconds / DT)); ++i) {
                    g.update(DT, limiter.update(DT, v));
                    world.follow(g);
                    const Eigen::Isometry3d l = g.foot_pose(Side::LEFT);
                    const Eigen::Isometry3d r = g.foot_pose(Side::RIGHT);
                    // joint targets must never jump: at most a few cm and a few degrees per 10 ms tick
                    ASSERT_LT((l.translation() - prev_l.translation()).norm(), 0.03) << to_string(g.state());
                    ASSERT_LT((r.translation() - prev_r.translation()).norm(), 0.03) << to_string(g.state());
                    ASSERT_LT(Eigen::AngleAxisd(l.linear() * prev_l.linear().transpose()).angle(), 0.1);
                    ASSERT_LT(Eigen::AngleAxisd(r.linear() * prev_r.linear().transpose()).angle(), 0.1);
                    // the planted foot does not move in the world; the torso moves smoothly
                    const Eigen::Isometry3d wl            = world.Hwf(g, Side::LEFT);
                    const Eigen::Isometry3d wr            = world.Hwf(g, Side::RIGHT);
                    const bool left_planted               = g.phase() == Phase::LEFT;
                    const Eigen::Isometry3d& planted_now  = left_planted ? wl : wr;
                    const Eigen::Isometry3d& planted_prev = left_planted ? prev_wl : prev_wr;
                    ASSERT_LT((planted_now.translation() - planted_prev.translation()).norm(), 1e-3)
                        << "planted foot slid at state " << to_string(g.state());
                    ASSERT_LT((world.Hwt(g).translation() - prev_wt.translation()).norm(), 0.02);
                    prev_l  = l;
                    prev_r  = r;
                    prev_wl = wl;
                    prev_wr = wr;
                    prev_wt = world.Hwt(g);
                }
            }
            EXPECT_EQ(g.state(), WalkState::STOPPED);
        }

        TEST(WalkGenerator, StoppingLeavesTheFeetTogetherAndStill) {
            WalkGenerator g;
            for (int i = 0; i < 300; ++i) {
                g.update(DT, {0.2, 0.05, 0.3});
            }
            for (int i = 0; i < 100; ++i) {
                g.update(DT, Eigen::Vector3d::Zero());
            }
            ASSERT_EQ(g.state(), WalkState::STOPPED);
            const Eigen::Isometry3d l = g.foot_pose(Side::LEFT);
            const Eigen::Isometry3d r = g.foot_pose(Side::RIGHT);
            EXPECT_NEAR(l.translation().y() - r.translation().y(), g.config().step.width, 1e-9);
            EXPECT_NEAR(l.translation().x(), r.translation().x(), 1e-9);
            EXPECT_NEAR(l.translation().z(), r.translation().z(), 1e-9);
            EXPECT_TRUE(l.linear().isApprox(r.linear(), 1e-9));
            for (int i = 0; i < 10; ++i) {
                g.update(DT, Eigen::Vector3d::Zero());
                EXPECT_TRUE(g.foot_pose(Side::LEFT).isApprox(l, 1e-12));
            }
        }

        TEST(WalkGenerator, StartingSwaysOverThePlantedFootWithoutLifting) {
            WalkGenerator g;
            const int n = static_cast<int>(std::lround(g.config().period / DT));
            for (int i = 0; i < n - 1; ++i) {
                g.update(DT, {0.2, 0.0, 0.0});
                ASSERT_EQ(g.state(), WalkState::STARTING);
                ASSERT_NEAR(g.Hps().translation().z(), 0.0, 1e-15);
            }
            g.update(DT, {0.2, 0.0, 0.0});
            EXPECT_EQ(g.state(), WalkState::WALKING);
            const double side = g.phase() == Phase::LEFT ? -1.0 : 1.0;
            EXPECT_NEAR(g.Hpt().translation().y(), side * g.config().torso.start_sway_offset.y(), 1e-9);
        }

        TEST(WalkGenerator, ChoosesTheFirstPlantedFootFromTheCommand) {
            WalkGenerator left_step;
            left_step.update(DT, {0.0, 0.1, 0.0});
            EXPECT_EQ(left_step.phase(), Phase::RIGHT);  // stepping left: the left foot swings first
            WalkGenerator right_turn;
            right_turn.update(DT, {0.0, 0.0, -0.5});
            EXPECT_EQ(right_turn.phase(), Phase::LEFT);
        }

        TEST(WalkGenerator, AStartCutShortReturnsWithoutLifting) {
            WalkGenerator g;
            for (int i = 0; i < 15; ++i) {
                g.update(DT, {0.2, 0.0, 0.0});
            }
            ASSERT_EQ(g.state(), WalkState::STARTING);
            for (int i = 0; i < 100; ++i) {
                g.update(DT, Eigen::Vector3d::Zero());
                ASSERT_NEAR(g.Hps().translation().z(), 0.0, 1e-15);
            }
            EXPECT_EQ(g.state(), WalkState::STOPPED);
            EXPECT_EQ(g.step_count(), 0U);
        }

        TEST(WalkGenerator, OnlySwitchWhenPlantedWaitsForTheSensors) {
            WalkConfig c;
            c.only_switch_when_planted = true;
            WalkGenerator g(c);
            // start and walk while the sensors keep saying the engine's own foot is the only one down
            int ticks = 0;
            while (g.state() != WalkState::WALKING) {
                g.update(DT, {0.2, 0, 0}, g.phase());
                ++ticks;
            }
            for (int i = 0; i < 100; ++i) {
                g.update(DT, {0.2, 0, 0}, g.phase());
            }
            EXPECT_EQ(g.step_count(), 0U);
            EXPECT_NEAR(g.time(), c.period, 1e-12);
            // touchdown reported: switch on the next update
            g.update(DT, {0.2, 0, 0}, Phase::DOUBLE);
            EXPECT_EQ(g.step_count(), 1U);
            EXPECT_GT(ticks, 0);
        }

        TEST(WalkGenerator, RejectsABadConfig) {
            WalkConfig c;
            c.step.apex_ratio = 0.0;
            EXPECT_THROW(WalkGenerator{c}, std::invalid_argument);
            WalkGenerator g;
            EXPECT_THROW(g.set_config(c), std::invalid_argument);
            EXPECT_DOUBLE_EQ(g.config().step.apex_ratio, 0.4);
        }

        TEST(WalkGenerator, UpdateDoesNotAllocate) {
            WalkGenerator g;
            g.update(DT, {0.1, 0, 0});
            const long before = g_allocations.load();
            for (int i = 0; i < 1000; ++i) {
                g.update(DT, {0.3, 0.05 * std::sin(i * 0.01), 0.2});
                (void)g.foot_pose(Side::LEFT);
                (void)g.foot_pose(Side::RIGHT);
            }
            EXPECT_EQ(g_allocations.load() - before, 0);
        }

    }  // namespace
}  // namespace kestrel::walk
