// SPDX-License-Identifier: MIT
#include "kestrel/sim/World.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <unistd.h>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "TestRobot.hpp"
#include "kestrel/sim/Error.hpp"
#include "kestrel/sim/Mjcf.hpp"

namespace kestrel::sim {
    namespace {

        WorldDescription one_robot(const std::filesystem::path& urdf) {
            WorldDescription w;
            w.robot = nugus_robot(urdf);
            w.robots.push_back({"red1_", Team::RED, Eigen::Vector3d(-1.0, 0.5, 0.3), nugus_stand_pose()});
            w.ball_position = Eigen::Vector3d(0.5, 0.0, w.ball.radius);
            return w;
        }

        // the same robot without any sensor noise, delay or variation, for tests of exact readings
        WorldDescription perfect_robot(const std::filesystem::path& urdf) {
            WorldDescription w = one_robot(urdf);
            w.noise            = NoiseDescription::perfect();
            return w;
        }

        double total_mass(const World& world) {
            double m = 0.0;
            for (int b = 0; b < world.model()->nbody; ++b) {
                m += world.model()->body_mass[b];
            }
            return m;
        }

        // the whole simulated state, for bitwise comparison
        std::vector<double> state(const World& world) {
            const mjModel* m = world.model();
            const mjData* d  = world.data();
            std::vector<double> s(d->qpos, d->qpos + m->nq);
            s.insert(s.end(), d->qvel, d->qvel + m->nv);
            s.push_back(d->time);
            return s;
        }

        // a gentle arm and head motion so the trajectory is not trivial
        void wave(World& world, int steps) {
            auto pose = nugus_stand_pose();
            for (int i = 0; i < steps; ++i) {
                if (i % 5 == 0) {
                    const double t = world.time();
                    pose[0]        = 1.71 + 0.5 * std::sin(2.0 * t);
                    pose[18]       = 0.4 * std::sin(1.3 * t);
                    world.set_servo_positions(0, pose);
                }
                world.step();
            }
        }

        TEST(World, StandsThirtySeconds) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World world(one_robot(urdf));
            const double target = world.Hft(0).translation().z();
            double lowest = 1e9, highest = -1e9, min_up = 1.0;
            for (int i = 0; i < 15000; ++i) {
                world.step();
                if (i % 50 == 0) {
                    const Eigen::Isometry3d H = world.Hft(0);
                    lowest                    = std::min(lowest, H.translation().z());
                    highest                   = std::max(highest, H.translation().z());
                    min_up                    = std::min(min_up, H.linear()(2, 2));
                }
            }
            EXPECT_NEAR(world.time(), 30.0, 1e-9);
            // the torso never leaves +-1 cm of the height it was placed at, and stays upright
            EXPECT_GT(lowest, target - 0.01);
            EXPECT_LT(highest, target + 0.01);
            EXPECT_NEAR(world.Hft(0).translation().z(), target, 0.01);
            EXPECT_GT(min_up, 0.95);
            // and it has not wandered
            EXPECT_LT((world.Hft(0).translation().head<2>() - Eigen::Vector2d(-1.0, 0.5)).norm(), 0.02);
        }

        TEST(World, SameSeedSameStepsIdenticalTrajectories) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description                 = one_robot(urdf);
            description.seed                 = 42;
            description.noise.servo_target   = 0.01;
            description.noise.joint_position = 0.002;
            description.noise.accelerometer  = 0.1;
            World a(description), b(description);
            a.place_ball({0.5, 0.0, 0.075}, {-1.0, 0.3, 0.0});
            b.place_ball({0.5, 0.0, 0.075}, {-1.0, 0.3, 0.0});
            for (int k = 0; k < 5; ++k) {
                wave(a, 200);
                wave(b, 200);
                const auto sa = state(a), sb = state(b);
                ASSERT_EQ(sa.size(), sb.size());
                EXPECT_EQ(std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(double)), 0) << "after " << a.time();
                const auto ra = a.read_sensors(0), rb = b.read_sensors(0);
                EXPECT_EQ(ra.joint_position, rb.joint_position);
                EXPECT_EQ(ra.accelerometer, rb.accelerometer);
            }
            // reset replays the same run
            const auto end = state(a);
            a.reset();
            a.place_ball({0.5, 0.0, 0.075}, {-1.0, 0.3, 0.0});
            for (int k = 0; k < 5; ++k) {
                wave(a, 200);
                a.read_sensors(0);
            }
            const auto again = state(a);
            EXPECT_EQ(std::memcmp(end.data(), again.data(), end.size() * sizeof(double)), 0);
        }

        TEST(World, SeedChangesTheNoise) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description                = one_robot(urdf);
            description.noise.accelerometer = 0.1;
            World a(description);
            description.seed = 1;
            World b(description);
            EXPECT_NE(a.read_sensors(0).accelerometer, b.read_sensors(0).accelerometer);
        }

        TEST(World, SensorsOfAStandingRobot) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World world(perfect_robot(urdf));
            world.step(1000);
            const RawSensors s = world.read_sensors(0);
            EXPECT_NEAR(s.time, 2.0, 1e-9);
            // specific force: +g along world z, seen in the torso frame
            const Eigen::Vector3d g_t = world.Hft(0).linear().transpose() * Eigen::Vector3d(0, 0, 9.81);
            EXPECT_LT((s.accelerometer - g_t).norm(), 0.1);
            EXPECT_LT(s.gyroscope.norm(), 0.05);
            // the feet carry the robot's weight
            double total = 0.0, left = 0.0;
            for (std::size_t i = 0; i < 8; ++i) {
                EXPECT_GE(s.foot_touch[i], 0.0);
                total += s.foot_touch[i];
                left += i < 4 ? s.foot_touch[i] : 0.0;
            }
            EXPECT_NEAR(total, 6.681 * 9.81, 0.05 * 6.681 * 9.81);
            EXPECT_GT(left, 0.3 * total);
            // encoder readings are whole counts near the true angle
            const auto q = world.joint_positions(0);
            for (std::size_t j = 0; j < q.size(); ++j) {
                const double counts = s.joint_position[j] / world.description().robot.encoder_resolution;
                EXPECT_NEAR(counts, std::round(counts), 1e-6);
                EXPECT_LE(std::abs(s.joint_position[j] - q[j]),
                          0.5 * world.description().robot.encoder_resolution + 1e-12);
            }
            // ground truth contacts: only the feet (and the ball) touch the floor
            for (const auto& c : world.contacts()) {
                if (c.geom1 == "ball" || c.geom2 == "ball") {
                    continue;
                }
                const bool feet = (c.geom1 == "floor" && c.geom2.find("_foot_box") != std::string::npos) ||
                                  (c.geom2 == "floor" && c.geom1.find("_foot_box") != std::string::npos);
                EXPECT_TRUE(feet) << c.geom1 << " / " << c.geom2;
            }
        }

        TEST(World, RealisticNoiseByDefaultAndSeedsMakeDifferentRobots) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            const NoiseDescription n;
            EXPECT_GT(n.gyroscope_bias, 0.0);
            EXPECT_GT(n.joint_backlash, 0.0);
            EXPECT_GT(n.sensor_latency, 0.0);
            EXPECT_GT(n.control_latency, 0.0);
            EXPECT_GT(n.mass_variation, 0.0);
            auto description = one_robot(urdf);
            description.seed = 3;
            World a(description), again(description);
            description.seed = 4;
            World b(description);
            World nominal(perfect_robot(urdf));
            // the seed draws the robot: another seed, another mass; the same seed, the same robot
            EXPECT_NE(total_mass(a), total_mass(b));
            EXPECT_EQ(total_mass(a), total_mass(again));
            EXPECT_NEAR(total_mass(a), total_mass(nominal), 0.05 * total_mass(nominal));
            for (World* w : {&a, &again, &b, &nominal}) {
                w->step(500);
            }
            const RawSensors ra = a.read_sensors(0), rb = b.read_sensors(0), r0 = nominal.read_sensors(0);
            EXPECT_EQ(ra.gyroscope, again.read_sensors(0).gyroscope);
            EXPECT_NE(ra.gyroscope, rb.gyroscope);
            // the noisy readings stay near the truth: a biased gyro of a still robot, a 1 g accelerometer
            EXPECT_LT(ra.gyroscope.norm(), 0.1);
            EXPECT_NEAR(ra.accelerometer.norm(), r0.accelerometer.norm(), 0.5);
            EXPECT_NE(ra.accelerometer, r0.accelerometer);
        }

        TEST(World, ServoTargetsActAfterTheControlLatency) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description                  = perfect_robot(urdf);
            description.noise.control_latency = 0.004;  // two 2 ms steps
            World world(description);
            const int actuator = mj_name2id(world.model(), mjOBJ_ACTUATOR, "red1_R_SHOULDER_PITCH");
            ASSERT_GE(actuator, 0);
            const double before = world.data()->ctrl[actuator];
            world.set_servo(0, 0, ServoTarget{0.5, 1.0, true});
            world.step();
            EXPECT_EQ(world.data()->ctrl[actuator], before);  // still on the bus
            world.step();
            world.step();
            EXPECT_EQ(world.data()->ctrl[actuator], 0.5);  // arrived
        }

        TEST(World, ReadingsDescribeTheStateOfSensorLatencyAgo) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description                     = perfect_robot(urdf);
            description.noise.sensor_latency     = 0.004;  // two steps
            description.robot.encoder_resolution = 0.0;    // exact angles
            World world(description);
            std::vector<std::vector<double>> truth;
            auto pose = nugus_stand_pose();
            for (int i = 0; i < 200; ++i) {
                pose[0] = 1.71 + 0.5 * std::sin(6.0 * world.time());
                world.set_servo_positions(0, pose);
                truth.push_back(world.joint_positions(0));
                world.step();
            }
            // the reading after step k is the truth before step k - 1: two steps old
            const RawSensors s = world.read_sensors(0);
            EXPECT_EQ(s.joint_position[0], truth[truth.size() - 2][0]);
            EXPECT_NE(s.joint_position[0], world.joint_positions(0)[0]);
        }

        TEST(World, GearPlayLagsTheEncoderOnAReversal) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description                     = perfect_robot(urdf);
            description.noise.joint_backlash     = 0.02;
            description.robot.encoder_resolution = 0.0;
            World world(description);
            auto pose       = nugus_stand_pose();
            double worst    = 0.0;
            double last_lag = 0.0;
            for (int i = 0; i < 1500; ++i) {
                pose[0] = 1.71 + 0.5 * std::sin(4.0 * world.time());
                world.set_servo_positions(0, pose);
                world.step();
                if (i % 5 == 0) {
                    const double lag = world.read_sensors(0).joint_position[0] - world.joint_positions(0)[0];
                    worst            = std::max(worst, std::abs(lag));
                    last_lag         = lag;
                }
            }
            // never more than half the play off, and off by about that much while the joint moves
            EXPECT_LE(worst, 0.01 + 1e-12);
            EXPECT_GT(worst, 0.009);
            EXPECT_NE(last_lag, 0.0);
        }

        TEST(World, TorqueOffIsLimp) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World world(one_robot(urdf));
            for (int s = 0; s < world.servo_count(); ++s) {
                world.set_servo(0, s, ServoTarget{0.0, 1.0, false});
            }
            world.step(1500);
            EXPECT_LT(world.Hft(0).translation().z(), 0.3);  // collapsed
        }

        TEST(World, TeleportRobotAndBall) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World world(one_robot(urdf));
            world.step(100);
            world.place_robot(0, Eigen::Vector3d(2.0, -1.0, 1.0), nugus_stand_pose());
            const Eigen::Isometry3d H = world.Hft(0);
            EXPECT_NEAR(H.translation().x(), 2.0, 1e-9);
            EXPECT_NEAR(H.translation().y(), -1.0, 1e-9);
            // feet flat on the ground
            for (const auto& s : world.Hfs(0)) {
                EXPECT_NEAR(s.linear()(2, 2), 1.0, 1e-3);
                EXPECT_LT(std::abs(s.translation().z()), 0.005);
            }
            // a rolling ball slows down on the turf
            world.place_ball({-2.0, 0.0, 0.075}, {1.5, 0.0, 0.0});
            world.step(250);
            const double v = world.vBf().x();
            EXPECT_GT(v, 0.5);
            EXPECT_LT(v, 1.5);
            EXPECT_NEAR(world.rBFf().z(), 0.075, 0.002);
            world.step(2500);
            EXPECT_LT(world.vBf().norm(), 0.05);
        }

        TEST(World, TwoRobotsKeepTheirOwnState) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description = one_robot(urdf);
            description.robots.push_back({"blue1_", Team::BLUE, Eigen::Vector3d(1.0, -0.5, 3.14), nugus_stand_pose()});
            World world(description);
            EXPECT_EQ(world.robot_count(), 2);
            world.step(250);
            EXPECT_NEAR(world.Hft(1).translation().x(), 1.0, 0.02);
            EXPECT_GT(world.Hft(1).translation().z(), 0.4);
            const Eigen::Vector3d x1 = world.Hft(1).linear().col(0);
            EXPECT_NEAR(std::atan2(x1.y(), x1.x()), 3.14, 0.02);  // facing -x
            EXPECT_NEAR(world.Hft(0).translation().x(), -1.0, 0.02);
        }

        TEST(World, LabSizedField) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description                      = one_robot(urdf);
            description.field.length              = 6.0;
            description.field.width               = 4.5;
            description.field.goal.width          = 1.8;
            description.field.goal_area_width     = 2.9;
            description.field.penalty_area_width  = 3.9;
            description.field.penalty_area_length = 1.9;
            description.field.goal_area_length    = 0.9;
            World world(description);
            // the floor covers the smaller field and its border, and the goals stand on its goal lines
            const mjModel* m = world.model();
            const int floor  = world.floor_geom();
            EXPECT_NEAR(m->geom_size[3 * floor + 0], 4.0, 1e-12);
            EXPECT_NEAR(m->geom_size[3 * floor + 1], 3.25, 1e-12);
            const int post = mj_name2id(m, mjOBJ_GEOM, "goal_post_own_left");
            EXPECT_NEAR(m->geom_pos[3 * post + 0], 3.0, 1e-12);
            EXPECT_NEAR(m->geom_pos[3 * post + 1], 0.95, 1e-12);
            world.step(500);
            EXPECT_GT(world.Hft(0).translation().z(), 0.4);
        }

        TEST(World, GeomLabels) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World world(one_robot(urdf));
            const mjModel* m = world.model();
            EXPECT_EQ(world.geom_labels()[static_cast<std::size_t>(mj_name2id(m, mjOBJ_GEOM, "ball"))], Label::BALL);
            EXPECT_EQ(world.geom_labels()[static_cast<std::size_t>(mj_name2id(m, mjOBJ_GEOM, "goal_post_own_left"))],
                      Label::GOAL);
            EXPECT_EQ(world.geom_labels()[static_cast<std::size_t>(mj_name2id(m, mjOBJ_GEOM, "net_own_back"))],
                      Label::ENVIRONMENT);
            EXPECT_EQ(world.geom_labels()[static_cast<std::size_t>(mj_name2id(m, mjOBJ_GEOM, "red1_torso_box0"))],
                      Label::ROBOT);
            EXPECT_EQ(world.geom_labels()[static_cast<std::size_t>(world.floor_geom())], Label::FIELD);
        }

        // the robot's whole linear momentum (kg m/s, field frame): its subtree mass times its centre of mass velocity
        Eigen::Vector3d robot_momentum(World& world, int robot) {
            world.sync();
            mj_subtreeVel(world.model(), world.data());
            const int root = mj_name2id(world.model(),
                                        mjOBJ_BODY,
                                        (world.description().robots[static_cast<std::size_t>(robot)].prefix +
                                         world.description().robot.model->link(0).name)
                                            .c_str());
            return world.model()->body_subtreemass[root] *
                   Eigen::Map<const Eigen::Vector3d>(world.data()->subtree_linvel +
                                                     3 * static_cast<std::ptrdiff_t>(root));
        }

        TEST(World, PushChangesTheMomentumByTheImpulse) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            // two identical robots in free fall, 3 m above the floor (nothing touches them for these 0.12 s); one
            // is pushed: the difference of their momenta is the push's impulse, whatever the servos do inside
            const auto description = perfect_robot(urdf);
            World pushed(description), free(description);
            Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
            H.translation()     = Eigen::Vector3d(-1.0, 0.5, 3.0);
            for (World* w : {&pushed, &free}) {
                w->place_robot(0, H, nugus_stand_pose());
            }
            const Eigen::Vector3d force(40.0, -25.0, 15.0);
            pushed.push(0, force, 0.1);  // 50 steps of 2 ms
            const Eigen::Vector3d p0 = robot_momentum(pushed, 0);
            pushed.step(60);
            free.step(60);
            const Eigen::Vector3d gained  = robot_momentum(pushed, 0) - p0 - (robot_momentum(free, 0) - p0);
            const Eigen::Vector3d impulse = force * 0.1;
            EXPECT_LT((gained - impulse).norm(), 0.01 * impulse.norm()) << gained.transpose();
            for (const auto& c : pushed.contacts()) {
                EXPECT_TRUE(c.geom1.rfind("red1_", 0) != 0 && c.geom2.rfind("red1_", 0) != 0) << c.geom1 << c.geom2;
            }
            // the push is over: no force is left on any body
            for (int i = 0; i < 6 * pushed.model()->nbody; ++i) {
                ASSERT_EQ(pushed.data()->xfrc_applied[i], 0.0) << i;
            }
            // the force acts at the torso origin, not its centre of mass: the pushed robot also turns
            EXPECT_GT((pushed.Hft(0).linear() - free.Hft(0).linear()).norm(), 1e-3);
        }

        TEST(World, PushOfNoDurationDoesNothingAndResetEndsAPush) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World a(perfect_robot(urdf)), b(perfect_robot(urdf));
            a.push(0, Eigen::Vector3d(100.0, 0.0, 0.0), 0.0);
            a.push(0, Eigen::Vector3d(100.0, 0.0, 0.0), 0.0009);  // under half a step
            a.step(50);
            b.step(50);
            const auto sa = state(a), sb = state(b);
            EXPECT_EQ(std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(double)), 0);
            a.push(0, Eigen::Vector3d(100.0, 0.0, 0.0), 5.0);
            a.reset();
            b.reset();
            a.step(50);
            b.step(50);
            const auto ra = state(a), rb = state(b);
            EXPECT_EQ(std::memcmp(ra.data(), rb.data(), ra.size() * sizeof(double)), 0);
        }

        TEST(World, PushRefusesImpossibleArguments) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World world(perfect_robot(urdf));
            const double nan = std::numeric_limits<double>::quiet_NaN();
            const double inf = std::numeric_limits<double>::infinity();
            const Eigen::Vector3d ok(10.0, 0.0, 0.0);
            struct Case {
                int robot;
                Eigen::Vector3d force;
                double duration;
                const char* expected;
            };
            const std::vector<Case> cases{
                {-1, ok, 0.1, "no robot -1"},
                {1, ok, 0.1, "no robot 1"},
                {0, Eigen::Vector3d(nan, 0.0, 0.0), 0.1, "finite"},
                {0, Eigen::Vector3d(0.0, inf, 0.0), 0.1, "finite"},
                {0, Eigen::Vector3d(0.0, 0.0, 1e6), 0.1, "at most"},
                {0, ok, -0.1, "duration"},
                {0, ok, nan, "duration"},
                {0, ok, inf, "duration"},
                {0, ok, 11.0, "duration"},
            };
            for (const auto& c : cases) {
                try {
                    world.push(c.robot, c.force, c.duration);
                    ADD_FAILURE() << "accepted " << c.expected;
                } catch (const Error& e) {
                    EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
                }
            }
        }

        // the robot with its links changed by `change`
        template <typename F>
        RobotSpec changed_robot(const RobotSpec& spec, F change) {
            std::vector<kinematics::Link> links = spec.model->links();
            change(links);
            RobotSpec out = spec;
            out.model     = std::make_shared<const kinematics::RobotModel>(spec.model->name(), links, "changed robot");
            return out;
        }

        // runs `steps` steps or until the world throws; the error's message, empty when none
        std::string run_until_error(World& world, int steps) {
            try {
                for (int i = 0; i < steps; ++i) {
                    world.step();
                }
            } catch (const Error& e) {
                return e.what();
            }
            return "";
        }

        // the NUgus with one link (and the links named like it) `factor` times as heavy
        RobotSpec heavier(const RobotSpec& spec, const std::string& link, double factor) {
            return changed_robot(spec, [&](auto& links) {
                for (auto& l : links) {
                    if (l.name.find(link) != std::string::npos && l.mass > 0.0) {
                        l.mass *= factor;
                        l.inertia *= factor;
                    }
                }
            });
        }

        TEST(World, HugeMassStopsWithAnErrorNamingWhatWentUnstable) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            // a torso of 10^20 times its mass on servos made for a 7 kg robot: MuJoCo's accelerations blow up a
            // quarter of a second in, and it would reset the whole world and go on from time 0
            auto description  = perfect_robot(urdf);
            description.robot = heavier(description.robot, "torso", 1e20);
            World world(description);
            const std::string what = run_until_error(world, 5000);
            ASSERT_FALSE(what.empty()) << "stepped 10 s; torso at " << world.Hft(0).translation().transpose();
            EXPECT_NE(what.find("simulation unstable in the step from t = 0.2"), std::string::npos) << what;
            EXPECT_NE(what.find("mjWARN_BADQACC"), std::string::npos) << what;
            EXPECT_NE(what.find("robot 0 ('red1_')"), std::string::npos) << what;
            EXPECT_NE(what.find("joint 'red1_"), std::string::npos) << what;
            // and the world stays stopped until it is reset
            try {
                world.step();
                FAIL() << "stepped on after an instability";
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find("reset() the world"), std::string::npos) << e.what();
            }
        }

        TEST(World, AWorldUnstableBeforeItsFirstStepIsRefused) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            // a head of 10^20 times its mass makes the inertia matrix singular at once
            auto description  = perfect_robot(urdf);
            description.robot = heavier(description.robot, "head", 1e20);
            try {
                World world(description);
                FAIL() << "built";
            } catch (const Error& e) {
                const std::string what = e.what();
                EXPECT_NE(what.find("unstable as placed"), std::string::npos) << what;
                EXPECT_NE(what.find("mjWARN_"), std::string::npos) << what;
                EXPECT_NE(what.find("robot 0 ('red1_')"), std::string::npos) << what;
            }
        }

        TEST(World, BadNumberInTheStateNamesTheJointAndRobotAndNeverContinues) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description = perfect_robot(urdf);
            description.robots.push_back({"blue1_", Team::BLUE, Eigen::Vector3d(1.0, -0.5, 0.0), nugus_stand_pose()});
            World world(description);
            world.step(100);
            const int joint = mj_name2id(world.model(), mjOBJ_JOINT, "blue1_left_knee_pitch");
            ASSERT_GE(joint, 0);
            struct Case {
                const char* warning;
                void (*corrupt)(World&, int);
            };
            const std::vector<Case> cases{
                {"mjWARN_BADQPOS", [](World& w, int j) { w.data()->qpos[w.model()->jnt_qposadr[j]] = 1e20; }},
                {"mjWARN_BADQVEL", [](World& w, int j) { w.data()->qvel[w.model()->jnt_dofadr[j]] = std::nan(""); }},
                {"mjWARN_BADQACC", [](World& w, int j) { w.data()->qvel[w.model()->jnt_dofadr[j]] = 1e9; }},
            };
            for (const auto& c : cases) {
                world.reset();
                world.step(10);
                const double t = world.time();
                c.corrupt(world, joint);
                const std::string what = run_until_error(world, 10);
                EXPECT_NE(what.find(c.warning), std::string::npos) << what;
                EXPECT_NE(what.find("t = " + std::to_string(t)), std::string::npos) << what;
                EXPECT_NE(what.find("blue1_"), std::string::npos) << what;
                EXPECT_NE(what.find("robot 1"), std::string::npos) << what;
                EXPECT_THROW(world.step(), Error);
            }
            // reset gives the described world back
            world.reset();
            world.step(50);
            EXPECT_NEAR(world.time(), 0.1, 1e-9);
        }

        TEST(World, NoMujocoLogFileIsEverWritten) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            const auto here = std::filesystem::current_path();
            const auto dir = std::filesystem::temp_directory_path() / ("kestrel_sim_log_" + std::to_string(::getpid()));
            std::filesystem::create_directories(dir);
            std::filesystem::current_path(dir);
            std::vector<std::string> messages;
            set_mujoco_message_sink([&](const char* m) { messages.emplace_back(m); });
            {
                World world(perfect_robot(urdf));
                world.step(10);
                world.data()->qvel[world.model()->nv - 1] = 1e9;  // the ball spins too fast
                EXPECT_FALSE(run_until_error(world, 10).empty());
                world.reset();
                world.data()->qpos[0] = std::nan("");
                EXPECT_FALSE(run_until_error(world, 10).empty());
            }
            set_mujoco_message_sink({});
            std::filesystem::current_path(here);
            // MuJoCo's own words went to the sink, not to a file
            ASSERT_EQ(messages.size(), 2U);
            EXPECT_NE(messages[0].find("QACC"), std::string::npos) << messages[0];
            EXPECT_NE(messages[1].find("QPOS"), std::string::npos) << messages[1];
            EXPECT_FALSE(std::filesystem::exists(dir / "MUJOCO_LOG.TXT"));
            EXPECT_FALSE(std::filesystem::exists(here / "MUJOCO_LOG.TXT"));
            std::filesystem::remove_all(dir);
        }

        TEST(World, OverlappingPlacementsAreRefusedNamingBoth) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto expect_error = [](const WorldDescription& w, const std::vector<std::string>& words) {
                try {
                    World world(w);
                    ADD_FAILURE() << "accepted";
                } catch (const Error& e) {
                    for (const auto& word : words) {
                        EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
                    }
                }
            };
            // two robots in the same place
            auto two = perfect_robot(urdf);
            two.robots.push_back({"blue1_", Team::BLUE, Eigen::Vector3d(-0.95, 0.5, 0.0), nugus_stand_pose()});
            expect_error(two, {"robot 0 ('red1_')", "robot 1 ('blue1_')", "overlap by", "-0.95"});
            // exactly the same place: so many contacts that MuJoCo's buffer is full, and still both are named
            auto same = perfect_robot(urdf);
            same.robots.push_back({"blue1_", Team::BLUE, same.robots[0].pose, nugus_stand_pose()});
            expect_error(same, {"robot 0 ('red1_')", "robot 1 ('blue1_')", "overlap by"});
            // the ball inside a robot
            auto ball          = perfect_robot(urdf);
            ball.ball_position = Eigen::Vector3d(-1.0, 0.5, 0.4);
            expect_error(ball, {"the ball", "robot 0 ('red1_')", "overlap by"});
            // a robot inside a goal post
            auto post           = perfect_robot(urdf);
            post.robots[0].pose = Eigen::Vector3d(4.5, 1.34, 0.0);
            expect_error(post, {"goal_post_own_left", "robot 0"});
            // a teleport below the floor is refused before the next step
            World world(perfect_robot(urdf));
            Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
            H.translation()     = Eigen::Vector3d(0.0, 2.0, 0.1);
            world.place_robot(0, H, nugus_stand_pose());
            try {
                world.step();
                FAIL() << "stepped";
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find("the field's 'floor'"), std::string::npos) << e.what();
            }
            // moved apart, it steps
            world.place_robot(0, Eigen::Vector3d(0.0, 2.0, 0.0), nugus_stand_pose());
            EXPECT_NO_THROW(world.step(10));
        }

        TEST(World, ImpossiblePlacementsAreRefusedNamingTheValue) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            World world(perfect_robot(urdf));
            const double nan = std::numeric_limits<double>::quiet_NaN();
            const auto stand = nugus_stand_pose();
            auto bent        = stand;
            bent[12]         = 1000.0;  // an absurd knee angle
            auto nan_joint   = stand;
            nan_joint[3]     = nan;
            const std::vector<std::pair<std::function<void()>, std::string>> cases{
                {[&] { world.place_robot(0, Eigen::Vector3d(nan, 0.0, 0.0), stand); }, "torso position (nan"},
                {[&] { world.place_robot(0, Eigen::Vector3d(0.0, 0.0, nan), stand); }, "yaw"},
                {[&] { world.place_robot(0, Eigen::Vector3d(1000.0, 0.0, 0.0), stand); }, "on the ground"},
                {[&] { world.place_robot(0, Eigen::Vector3d(0.0, -600.0, 0.0), stand); }, "(0, -600, 0)"},
                {[&] { world.place_robot(0, Eigen::Vector3d(0.0, 0.0, 0.0), bent); }, "outside its range"},
                {[&] { world.place_robot(0, Eigen::Vector3d(0.0, 0.0, 0.0), nan_joint); }, "not finite"},
                {[&] { world.place_robot(0, Eigen::Vector3d(0.0, 0.0, 0.0), std::vector<double>(3, 0.0)); },
                 "expected 20"},
                {[&] { world.place_robot(2, Eigen::Vector3d(0.0, 0.0, 0.0), stand); }, "no robot 2"},
                {[&] { world.place_ball(Eigen::Vector3d(0.0, 0.0, -1.0)); }, "ball's centre (0, 0, -1)"},
                {[&] { world.place_ball(Eigen::Vector3d(0.0, 0.0, 0.02)); }, "radius"},
                {[&] { world.place_ball(Eigen::Vector3d(nan, 0.0, 0.1)); }, "ball's centre (nan"},
                {[&] { world.place_ball(Eigen::Vector3d(80.0, 0.0, 0.1)); }, "on the ground"},
                {[&] { world.place_ball(Eigen::Vector3d(0.0, 0.0, 1000.0)); }, "20 m"},
                {[&] { world.place_ball(Eigen::Vector3d(0.0, 0.0, 0.075), Eigen::Vector3d(1e9, 0, 0)); }, "velocity"},
                {[&] {
                     world.set_servo(0, 0, ServoTarget{nan, 1.0, true});
                 },
                 "must be finite"},
                {[&] {
                     world.set_servo(0, 0, ServoTarget{0.0, nan, true});
                 },
                 "must be finite"},
            };
            for (const auto& [call, expected] : cases) {
                try {
                    call();
                    ADD_FAILURE() << "accepted: " << expected;
                } catch (const Error& e) {
                    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
                }
            }
            // the world was left as it was
            EXPECT_NO_THROW(world.step(10));
            // a little outside a range is what a fall leaves: accepted
            auto fallen = stand;
            fallen[12]  = 2.7 + 0.1;  // R_KNEE, range [0, 2.7]
            EXPECT_NO_THROW(world.place_robot(0, Eigen::Vector3d(0.0, 2.0, 0.0), fallen));
        }

        TEST(World, TheLargestRobotAllowedStepsWithinMuJoCosStack) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            // the NUgus filled up to MAX_ROBOT_LINKS with small hinged links on its torso: MuJoCo sizes its stack
            // from the model, so it steps without "Stack overflow"
            auto description  = perfect_robot(urdf);
            description.robot = changed_robot(description.robot, [](auto& links) {
                const int n = MAX_ROBOT_LINKS - static_cast<int>(links.size());
                for (int i = 0; i < n; ++i) {
                    kinematics::Link l;
                    l.name         = "extra" + std::to_string(i);
                    l.joint_name   = "extra_joint" + std::to_string(i);
                    l.parent       = 0;
                    l.joint_type   = kinematics::JointType::REVOLUTE;
                    l.limits.lower = -0.1;
                    l.limits.upper = 0.1;
                    l.rJPp         = Eigen::Vector3d(0.0, 0.0, 0.001 * i);
                    l.mass         = 0.001;
                    l.inertia      = 1e-7 * Eigen::Matrix3d::Identity();
                    links.push_back(l);
                }
            });
            World world(description);
            EXPECT_EQ(world.model()->nbody, 1 + 1 + MAX_ROBOT_LINKS);  // world, ball, the robot
            EXPECT_NO_THROW(world.step(20));
            EXPECT_LT(world.data()->maxuse_stack, world.model()->nstack);
        }

        TEST(World, BadInputGivesAClearError) {
            // impossible field (robot folders with bad files: robot/common/tests/RobotLoader_test.cpp)
            WorldDescription w;
            w.field.length = -1.0;
            EXPECT_THROW(World{w}, field::InvalidField);
        }

        TEST(World, MujocoCompileErrorIsReported) {
            KESTREL_NUGUS_OR_SKIP(urdf);
            auto description = one_robot(urdf);
            // a servo whose torque range is empty passes our checks but not MuJoCo's compiler
            description.robot.servos[3].parameters.force_limit = -1.0;
            try {
                World world(description);
                FAIL() << "compiled";
            } catch (const Error& e) {
                const std::string what = e.what();
                EXPECT_NE(what.find("MuJoCo could not compile the generated world"), std::string::npos) << what;
                EXPECT_NE(what.find("red1_L_SHOULDER_ROLL"), std::string::npos) << what;
            }
        }

    }  // namespace
}  // namespace kestrel::sim
