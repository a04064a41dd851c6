// SPDX-License-Identifier: MIT
// Motion benchmarks: the walk engine plus both legs' IK per control tick, and one walking simulated NUgus with its
// control (real-time factor), with physics alone as the peer. Then (unless --no-speeds) the fastest walks held
// without a fall: forward for 60 s, side-steps and turns for 30 s, on the shipped Walk.yaml.
#include <cstring>
#include <iostream>
#include <vector>

#include <benchmark/benchmark.h>

#include "SimWalker.hpp"
#include "kestrel/math/Rotation.hpp"

namespace {

    using kestrel::walk::LegSolver;
    using kestrel::walk::Side;
    using kestrel::walk::VelocityLimiter;
    using kestrel::walk::WalkGenerator;
    namespace test = kestrel::walk::test;

    // walk engine + both legs' IK, one 10 ms control tick, walking at 0.3 m/s while turning
    void walk_and_ik_tick(benchmark::State& state) {
        const auto file  = test::walk_file();
        const auto model = kestrel::kinematics::parse_urdf_file(kestrel::nugus::robot_files().urdf);
        WalkGenerator walk(file.walk);
        VelocityLimiter limiter(file.walk.acceleration);
        LegSolver legs(model, test::nugus_joints());
        std::vector<double> q(kestrel::nugus::SERVO_COUNT, 0.0);
        long iterations = 0;
        for (auto _ : state) {
            walk.update(0.01, limiter.update(0.01, {0.3, 0.0, 0.2}));
            const auto s = legs.solve(walk.foot_pose(Side::LEFT), walk.foot_pose(Side::RIGHT), q);
            iterations += s.iterations;
            benchmark::DoNotOptimize(q.data());
        }
        state.counters["LM_steps_per_tick"] =
            benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
    }
    BENCHMARK(walk_and_ik_tick)->Unit(benchmark::kMicrosecond);

    // the walk engine alone (no IK)
    void walk_engine_tick(benchmark::State& state) {
        WalkGenerator walk(test::walk_file().walk);
        VelocityLimiter limiter(walk.config().acceleration);
        for (auto _ : state) {
            walk.update(0.01, limiter.update(0.01, {0.3, 0.0, 0.2}));
            benchmark::DoNotOptimize(walk.foot_pose(Side::LEFT));
            benchmark::DoNotOptimize(walk.foot_pose(Side::RIGHT));
        }
    }
    BENCHMARK(walk_engine_tick)->Unit(benchmark::kMicrosecond);

    constexpr int EPISODE_TICKS = 500;  ///< 5 s of walking at 0.2 m/s, after the robot's 1 s stand
    const Eigen::Vector3d EPISODE_COMMAND(0.2, 0.0, 0.0);

    /// what one episode's control sent, tick by tick: the walking robot's servo targets, made once
    const std::vector<std::vector<double>>& episode_targets() {
        static const std::vector<std::vector<double>> targets = [] {
            test::SimWalker robot;
            robot.run(1.0, Eigen::Vector3d::Zero());
            std::vector<std::vector<double>> out;
            for (int t = 0; t < EPISODE_TICKS; ++t) {
                robot.tick(EPISODE_COMMAND);
                out.push_back(robot.targets());
            }
            return out;
        }();
        return targets;
    }

    /// time per 10 ms control tick (shown as e.g. 160us) and the real-time factor
    void tick_counters(benchmark::State& state) {
        const auto ticks = static_cast<double>(state.iterations()) * EPISODE_TICKS;
        state.counters["per_tick"] =
            benchmark::Counter(ticks, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
        state.counters["real_time_factor"] = benchmark::Counter(ticks * 0.01, benchmark::Counter::kIsRate);
    }

    // one walking episode of a simulated robot with its control, per tick: engine, IK, servo targets, 5 physics
    // steps of 2 ms; each iteration starts from a fresh robot after its 1 s stand (built outside the timing)
    void walking_robot_tick(benchmark::State& state) {
        for (auto _ : state) {
            state.PauseTiming();
            test::SimWalker robot;
            robot.run(1.0, Eigen::Vector3d::Zero());
            state.ResumeTiming();
            for (int t = 0; t < EPISODE_TICKS; ++t) {
                robot.tick(EPISODE_COMMAND);
            }
        }
        tick_counters(state);
    }
    BENCHMARK(walking_robot_tick)->Unit(benchmark::kMillisecond)->MinTime(3.0);

    // peer: the same episode's physics without the control: the recorded servo targets replayed into the same
    // world, so both sides simulate the same walking motion and differ only by the walk engine and IK
    void physics_only_tick(benchmark::State& state) {
        const auto& targets = episode_targets();
        for (auto _ : state) {
            state.PauseTiming();
            test::SimWalker robot;
            robot.run(1.0, Eigen::Vector3d::Zero());
            state.ResumeTiming();
            for (const std::vector<double>& tick : targets) {
                for (int s = 0; s < static_cast<int>(tick.size()); ++s) {
                    robot.world().set_servo(
                        0, s, kestrel::sim::ServoTarget{tick[static_cast<std::size_t>(s)], 1.0, true});
                }
                robot.world().step(test::SimWalker::SUBSTEPS);
            }
        }
        tick_counters(state);
    }
    BENCHMARK(physics_only_tick)->Unit(benchmark::kMillisecond)->MinTime(3.0);

    /// Highest command of a ladder held for `seconds` without a fall; prints each attempt.
    double fastest(const char* what, const std::vector<double>& ladder, int axis, double seconds) {
        double best = 0.0;
        for (double v : ladder) {
            test::SimWalker robot;
            Eigen::Vector3d command = Eigen::Vector3d::Zero();
            command[axis]           = v;
            robot.run(1.0, Eigen::Vector3d::Zero());
            const Eigen::Vector3d start = robot.world().Hft(0).translation();
            // follow the heading so turns report their true rate (the step yaw limit caps it)
            double yaw    = kestrel::math::yaw_of(robot.world().Hft(0).linear());
            double turned = 0.0;
            bool up       = true;
            double t      = 0.0;
            for (; t < seconds && up; t += test::SimWalker::CONTROL_DT) {
                robot.tick(command);
                const double now = kestrel::math::yaw_of(robot.world().Hft(0).linear());
                turned += kestrel::math::wrap_angle(now - yaw);
                yaw = now;
                up  = !robot.fallen();
            }
            const double moved = (robot.world().Hft(0).translation() - start).head<2>().norm();
            std::cout << "  " << what << " " << v << ": " << (up ? "up for " : "FELL at ") << t << " s, moved " << moved
                      << " m (" << moved / t << " m/s), turned " << turned << " rad (" << turned / t << " rad/s)\n";
            if (!up) {
                break;
            }
            best = v;
        }
        return best;
    }

}  // namespace

int main(int argc, char** argv) {
    bool speeds = true;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--no-speeds") == 0) {
            speeds = false;
        } else {
            args.push_back(argv[i]);
        }
    }
    int n = static_cast<int>(args.size());
    benchmark::Initialize(&n, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    if (speeds) {
        std::cout << "fastest walks without a fall (simulated NUgus, Walk.yaml):\n";
        const double fwd  = fastest("forward m/s", {0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6}, 0, 60.0);
        const double side = fastest("sideways m/s", {0.1, 0.15, 0.2, 0.25, 0.3}, 1, 30.0);
        const double turn = fastest("turn rad/s", {0.5, 0.75, 1.0, 1.25, 1.5}, 2, 30.0);
        std::cout << "fastest forward " << fwd << " m/s (60 s), sideways " << side << " m/s (30 s), turn " << turn
                  << " rad/s (30 s)\n";
    }
    return 0;
}
