// SPDX-License-Identifier: MIT
// The push thresholds (slow): for seeds 7-9, standing and walking at 0.15 m/s, pushed from behind, from the front
// and from the left side, a bisection over the impulse (0-16 N s, 0.1 s pushes) finds the largest push the robot
// survives: below it the robot stays up by its own Stability (no FALLEN; a FALLING it recovers from is a wobble)
// and by the truth; at the first impulse it does not, it detects the fall (FALLEN), gets up (measured STANDING) and
// carries on (walks again, or stands). The robot's fall detection agrees with the truth at every probe, and no
// get-up is taken for a leg servo fault. Prints every probe and the thresholds.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "PushTrial.hpp"

namespace kestrel::scenario {
    namespace {

        constexpr double MAX_IMPULSE = 16.0;  ///< N s, the robot falls at this for sure (checked)
        constexpr int BISECTIONS     = 6;     ///< 16 / 2^6 = 0.25 N s resolution

        TEST(PushScenario, ThresholdsStandingAndWalking) {
            struct Direction {
                const char* name;
                Eigen::Vector3d u;  ///< the force's direction in the field; the robot faces +x
            };
            const Direction directions[] = {{"from behind", Eigen::Vector3d::UnitX()},
                                            {"from the front", -Eigen::Vector3d::UnitX()},
                                            {"from the left", -Eigen::Vector3d::UnitY()}};
            std::vector<std::string> table;
            double stood_after_sum = 0.0;
            int attempts_sum       = 0;
            int falls              = 0;
            for (const bool walking : {false, true}) {
                const Eigen::Vector3d velocity = walking ? Eigen::Vector3d(0.15, 0.0, 0.0) : Eigen::Vector3d::Zero();
                for (const Direction& d : directions) {
                    for (std::uint64_t seed = 7; seed <= 9; ++seed) {
                        double up        = 0.0;          // survived (an impulse of 0 trivially)
                        double down      = MAX_IMPULSE;  // fell
                        PushOutcome fall = push_trial(seed, velocity, d.u, down);
                        ASSERT_FALSE(fall.stayed_up()) << d.name << " seed " << seed << "\n" << fall.events;
                        for (int i = 0; i < BISECTIONS; ++i) {
                            const double mid = 0.5 * (up + down);
                            PushOutcome o    = push_trial(seed, velocity, d.u, mid);
                            std::printf("%s %s seed %llu: %.2f N s: %s (measured %s, truth %s)\n",
                                        walking ? "walking" : "standing",
                                        d.name,
                                        static_cast<unsigned long long>(seed),
                                        mid,
                                        o.stayed_up() ? "stays up" : "falls",
                                        o.detected_fall       ? "FALLEN"
                                        : o.measured_unstable ? "FALLING, recovered"
                                                              : "up",
                                        o.truth_fell ? "fell" : "up");
                            // the robot's measurement and the truth agree on a fall
                            EXPECT_EQ(o.detected_fall, o.truth_fell) << o.events;
                            EXPECT_FALSE(o.leg_fault) << o.events;
                            if (o.stayed_up()) {
                                up = mid;
                            } else {
                                down = mid;
                                fall = o;
                            }
                        }
                        // just above the threshold: detected, up again, carrying on
                        EXPECT_TRUE(fall.detected_fall) << fall.events;
                        EXPECT_TRUE(fall.stood_again) << fall.events;
                        if (walking) {
                            EXPECT_GT(fall.walked_after, 0.15) << fall.events;
                        } else {
                            EXPECT_TRUE(fall.standing_at_end) << fall.events;
                        }
                        if (fall.stood_again) {
                            stood_after_sum += fall.stood_after;
                            attempts_sum += fall.get_up_attempts;
                            ++falls;
                        }
                        char line[200];
                        std::snprintf(line,
                                      sizeof(line),
                                      "%-8s %-14s seed %llu: stays up at %.2f N s, falls at %.2f N s (got up: %s, "
                                      "%.1f s after the push, %d attempt(s))",
                                      walking ? "walking" : "standing",
                                      d.name,
                                      static_cast<unsigned long long>(seed),
                                      up,
                                      down,
                                      fall.stood_again ? "yes" : "no",
                                      fall.stood_after,
                                      fall.get_up_attempts);
                        table.emplace_back(line);
                    }
                }
            }
            std::printf("push thresholds (0.1 s pushes at the torso, seeds 7-9):\n");
            for (const auto& line : table) {
                std::printf("  %s\n", line.c_str());
            }
            if (falls > 0) {
                std::printf(
                    "the falls just above the thresholds: %d, standing again %.2f s after the push on average, "
                    "%.2f get-up attempts on average\n",
                    falls,
                    stood_after_sum / falls,
                    static_cast<double>(attempts_sum) / falls);
            }
        }

    }  // namespace
}  // namespace kestrel::scenario
