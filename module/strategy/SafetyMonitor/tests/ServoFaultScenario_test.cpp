// SPDX-License-Identifier: MIT
// Servo faults on the walking simulated NUgus (seed 7: its variation and realistic sensor noise), injected 2 s into
// the walk: each fault is detected from the robot's own readings and reported (ServoHealth and a log line). A leg
// servo's fault stops the walk, and the robot stands still (or lies still when it went down) and never tries to get
// up on the broken leg; an arm servo's fault is reported and the robot keeps walking. The truth only judges.
#include <chrono>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "FaultScenario.hpp"

namespace kestrel::scenario {
    namespace {

        using message::platform::InjectServoFault;
        using Kind   = InjectServoFault::Kind;
        using Health = message::input::ServoHealth;
        using nugus::ServoID;
        namespace dynamixel = message::platform::dynamixel;

        constexpr std::uint64_t SEED = 7;
        constexpr double FAULT_AT    = 2.0;  ///< s, the walk is under way
        constexpr double RUN_FOR     = 8.0;  ///< s in all

        Clock::time_point seconds(double s) {
            return Clock::time_point(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)));
        }

        struct Trial {
            std::string events;
            double walked_after = 0.0;           ///< m (truth), from 2.5 s after the fault to the end
            bool fell           = false;         ///< the truth
            Health::Servo health;                ///< the faulty servo's health at the end
            double stopped_at = -1.0;            ///< s, the first walk STOPPED after the fault (-1: never)
            double still_for  = 0.0;             ///< m (truth) moved from 0.5 s after stopped_at to the end
            std::unique_ptr<Scenario> scenario;  ///< kept for the assertions
            const Player* player = nullptr;
        };

        /// Walks at 0.15 m/s, injects `fault` at FAULT_AT, runs to RUN_FOR.
        Trial run(ServoID servo, Kind kind, double heating_rate = 5.0, std::uint8_t bits = 0) {
            Trial r;
            r.scenario  = std::make_unique<Scenario>(SEED, Eigen::Vector3d(0.15, 0.0, 0.0));
            Scenario& s = *r.scenario;
            s.run_for(FAULT_AT - 0.05);
            auto fault            = std::make_unique<InjectServoFault>();
            fault->servo          = static_cast<int>(servo);
            fault->kind           = kind;
            fault->at             = seconds(FAULT_AT);
            fault->heating_rate   = heating_rate;
            fault->hardware_error = bits;
            s.emit(std::move(fault));
            s.run_for(RUN_FOR - FAULT_AT + 0.05);
            r.player       = s.player;
            r.events       = s.player->text();
            r.walked_after = s.judge->moved_since(seconds(FAULT_AT + 2.5));
            r.fell         = s.judge->fell;
            if (s.player->health) {
                r.health = s.player->health->servos[static_cast<std::size_t>(servo)];
            }
            for (const auto& e : s.player->events) {
                const double t = std::stod(e.substr(0, e.find(' ')));
                if (t > FAULT_AT && e.find("walk STOPPED") != std::string::npos) {
                    r.stopped_at = t;
                    r.still_for  = s.judge->moved_since(seconds(t + 0.5));
                    break;
                }
            }
            return r;
        }

        /// The first line naming `what` comes at or after `from` and before `until` (s).
        ::testing::AssertionResult said_between(const Trial& r, const std::string& what, double from, double until) {
            for (const auto& e : r.player->events) {
                if (e.find(what) != std::string::npos) {
                    const double t = std::stod(e.substr(0, e.find(' ')));
                    if (t >= from && t < until) {
                        return ::testing::AssertionSuccess();
                    }
                    return ::testing::AssertionFailure()
                           << "'" << what << "' at " << t << " s, expected in [" << from << ", " << until << ")\n"
                           << r.events;
                }
            }
            return ::testing::AssertionFailure() << "never said '" << what << "'\n" << r.events;
        }

        /// A leg fault: the play stops for it, and no get-up script is tried on the broken leg.
        void expect_stopped_for(const Trial& r, const std::string& servo) {
            EXPECT_TRUE(said_between(r, "SafetyMonitor: servo " + servo, FAULT_AT, RUN_FOR));
            EXPECT_FALSE(r.player->said("playing StandUp")) << r.events;
            EXPECT_FALSE(r.player->said("play resumes")) << r.events;
        }

        TEST(ServoFaultScenario, AHealthyWalkReportsNoFault) {
            Scenario s(SEED, Eigen::Vector3d(0.15, 0.0, 0.0));
            const Eigen::Vector3d start = s.world.Hft(0).translation();
            s.run_for(RUN_FOR);
            ASSERT_TRUE(s.player->health) << s.player->text();
            for (const auto& servo : s.player->health->servos) {
                EXPECT_EQ(servo.state, Health::State::OK) << s.player->text();
            }
            EXPECT_FALSE(s.player->said("ServoHealth: servo")) << s.player->text();
            EXPECT_FALSE(s.player->said("SafetyMonitor")) << s.player->text();
            EXPECT_GT((s.judge->rTFf - start).head<2>().norm(), 0.8) << s.player->text();
        }

        TEST(ServoFaultScenario, ALegServoThatStopsAnsweringStopsTheWalkAndTheRobotStandsStill) {
            const Trial r = run(ServoID::L_KNEE, Kind::NO_ANSWER);
            // three reads of 10 ms without a status packet
            EXPECT_TRUE(said_between(r,
                                     "ServoHealth: servo L_KNEE FAULT (no answer: 3 reads without a status packet)",
                                     FAULT_AT,
                                     FAULT_AT + 0.05));
            expect_stopped_for(r, "L_KNEE");
            ASSERT_GT(r.stopped_at, FAULT_AT) << r.events;
            EXPECT_TRUE(said_between(r, "standing still (Stand)", r.stopped_at, RUN_FOR));
            EXPECT_LT(r.still_for, 0.05) << r.events;
            EXPECT_FALSE(r.fell) << r.events;
            EXPECT_EQ(r.health.reason, Health::Reason::NO_ANSWER);
        }

        TEST(ServoFaultScenario, ALimpLegServoIsFoundNotFollowingAndTheFallenRobotLiesStill) {
            const Trial r = run(ServoID::R_KNEE, Kind::TORQUE_OFF);
            // the knee gives way under the robot: far from its goal within half a second
            EXPECT_TRUE(said_between(r, "ServoHealth: servo R_KNEE FAULT (not following its goal", FAULT_AT, 2.6));
            expect_stopped_for(r, "R_KNEE");
            EXPECT_TRUE(r.fell) << r.events;
            EXPECT_TRUE(said_between(r, "lying still (Relax)", FAULT_AT, RUN_FOR));
            // limp on the ground proves nothing: the fault stays
            EXPECT_EQ(r.health.state, Health::State::FAULT) << r.events;
            EXPECT_EQ(r.health.reason, Health::Reason::NOT_FOLLOWING) << r.events;
        }

        TEST(ServoFaultScenario, AnOverheatingLegServoStopsTheWalkWhileHotAndIsAFaultAtItsLimit) {
            // 12 degrees C per s from 40: hot (70) at 4.5 s, the limit (80) at 5.33 s
            const Trial r = run(ServoID::L_HIP_PITCH, Kind::OVERHEATING, 12.0);
            EXPECT_TRUE(said_between(r, "ServoHealth: servo L_HIP_PITCH WARNING (hot), 70 degrees C", 4.4, 4.6));
            EXPECT_TRUE(said_between(
                r, "ServoHealth: servo L_HIP_PITCH FAULT (hardware error: overheating), 80 degrees C", 5.3, 5.4));
            expect_stopped_for(r, "L_HIP_PITCH");
            EXPECT_GT(r.stopped_at, 4.5) << r.events;
            EXPECT_TRUE(said_between(r, "standing still (Stand)", r.stopped_at, RUN_FOR));
            EXPECT_LT(r.still_for, 0.05) << r.events;
        }

        TEST(ServoFaultScenario, ALegOverloadErrorStopsTheWalk) {
            const Trial r = run(ServoID::R_ANKLE_ROLL, Kind::HARDWARE_ERROR, 5.0, dynamixel::OVERLOAD_ERROR);
            EXPECT_TRUE(said_between(
                r, "ServoHealth: servo R_ANKLE_ROLL FAULT (hardware error: overload)", FAULT_AT, FAULT_AT + 0.02));
            expect_stopped_for(r, "R_ANKLE_ROLL");
            ASSERT_GT(r.stopped_at, FAULT_AT) << r.events;
            EXPECT_LT(r.still_for, 0.05) << r.events;
        }

        TEST(ServoFaultScenario, ArmServoFaultsAreReportedAndTheRobotKeepsWalking) {
            struct Case {
                ServoID servo;
                Kind kind;
                const char* detected;  ///< the ServoHealth line
            };
            const Case cases[] = {
                {ServoID::L_SHOULDER_PITCH, Kind::NO_ANSWER, "servo L_SHOULDER_PITCH FAULT (no answer"},
                // the elbow is bent while walking: limp, gravity straightens it
                {ServoID::R_ELBOW, Kind::TORQUE_OFF, "servo R_ELBOW FAULT (not following its goal"},
                {ServoID::R_SHOULDER_ROLL, Kind::OVERHEATING, "servo R_SHOULDER_ROLL FAULT (hardware error: overh"},
            };
            for (const Case& c : cases) {
                const Trial r = run(c.servo, c.kind, 12.0);
                EXPECT_TRUE(said_between(r, std::string("ServoHealth: ") + c.detected, FAULT_AT, RUN_FOR));
                EXPECT_TRUE(r.player->said("is not one the robot stands on: it keeps playing")) << r.events;
                EXPECT_FALSE(r.player->said("stopping the play")) << r.events;
                EXPECT_EQ(r.stopped_at, -1.0) << r.events;
                EXPECT_GT(r.walked_after, 0.5) << r.events;
                EXPECT_FALSE(r.fell) << r.events;
            }
        }

    }  // namespace
}  // namespace kestrel::scenario
