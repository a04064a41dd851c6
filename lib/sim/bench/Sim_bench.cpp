// SPDX-License-Identifier: MIT
// Physics real-time factor for 1, 2 and 4 standing robots, against MuJoCo's bare mj_step on the same model (the
// peer: our World adds indexing, sensors and servo handling around it), and milliseconds per 640 x 480 head-camera
// frame for RGB, labels (+ depth) and both.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "kestrel/nugus/SimRobot.hpp"
#include "kestrel/sim/Renderer.hpp"
#include "kestrel/sim/World.hpp"

namespace {

    using namespace kestrel::sim;

    std::unique_ptr<World> world_with(int robots) {
        WorldDescription w;
        w.robot = kestrel::nugus::sim_robot();
        for (int i = 0; i < robots; ++i) {
            std::string prefix = "r";  // built in steps: g++ 12 warns falsely (-Wrestrict) on "r" + s + "_"
            prefix += std::to_string(i);
            prefix += '_';
            w.robots.push_back({prefix,
                                i % 2 == 0 ? Team::RED : Team::BLUE,
                                Eigen::Vector3d(-2.0 + 1.2 * i, 0.5 * (i % 2), 0.0),
                                kestrel::nugus::stand_pose()});
        }
        w.ball_position = Eigen::Vector3d(0.3, -1.0, w.ball.radius);
        return std::make_unique<World>(w);
    }

    // one simulated second per iteration: 500 steps of 2 ms, sensors read at 100 Hz as the platform module does
    void BM_Physics(benchmark::State& state) {
        const int robots = static_cast<int>(state.range(0));
        auto world       = world_with(robots);
        if (!world) {
            return;
        }
        double simulated = 0.0;
        for (auto _ : state) {
            for (int i = 0; i < 100; ++i) {
                world->step(5);
                for (int r = 0; r < robots; ++r) {
                    benchmark::DoNotOptimize(world->read_sensors(r));
                }
            }
            simulated += 1.0;
        }
        state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
    }
    BENCHMARK(BM_Physics)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

    // the peer: MuJoCo's own mj_step loop on the same compiled model, no sensors read
    void BM_Physics_MujocoPeer(benchmark::State& state) {
        const int robots = static_cast<int>(state.range(0));
        auto world       = world_with(robots);
        if (!world) {
            return;
        }
        const mjModel* m = world->model();
        mjData* d        = world->data();
        double simulated = 0.0;
        for (auto _ : state) {
            for (int i = 0; i < 500; ++i) {
                mj_step(m, d);
            }
            simulated += 1.0;
        }
        state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
    }
    BENCHMARK(BM_Physics_MujocoPeer)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

    void render(benchmark::State& state, const Channels& channels) {
        auto world = world_with(1);
        if (!world) {
            return;
        }
        world->step(100);
        Renderer renderer(*world);
        for (auto _ : state) {
            benchmark::DoNotOptimize(renderer.render_camera(0, channels));
        }
    }
    void BM_Camera_Rgb(benchmark::State& state) {
        render(state, Channels{true, false, false});
    }
    void BM_Camera_LabelsDepth(benchmark::State& state) {
        render(state, Channels{false, true, true});
    }
    void BM_Camera_All(benchmark::State& state) {
        render(state, Channels{true, true, true});
    }
    BENCHMARK(BM_Camera_Rgb)->Unit(benchmark::kMillisecond)->UseRealTime();
    BENCHMARK(BM_Camera_LabelsDepth)->Unit(benchmark::kMillisecond)->UseRealTime();
    BENCHMARK(BM_Camera_All)->Unit(benchmark::kMillisecond)->UseRealTime();

    void BM_Overview(benchmark::State& state) {
        auto world = world_with(2);
        if (!world) {
            return;
        }
        Renderer renderer(*world);
        for (auto _ : state) {
            benchmark::DoNotOptimize(renderer.render_overview());
        }
    }
    BENCHMARK(BM_Overview)->Unit(benchmark::kMillisecond)->UseRealTime();

    void BM_BuildWorld(benchmark::State& state) {
        for (auto _ : state) {
            benchmark::DoNotOptimize(world_with(1));
        }
    }
    BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMillisecond)->UseRealTime();

    // prints the console table, then the ratio of our stepping to the MuJoCo peer for each robot count
    class RatioReporter : public benchmark::ConsoleReporter {
    public:
        void ReportRuns(const std::vector<Run>& runs) override {
            ConsoleReporter::ReportRuns(runs);
            for (const auto& run : runs) {
                const auto counter = run.counters.find("real_time_factor");
                if (counter != run.counters.end()) {
                    factors_[run.benchmark_name()] = counter->second.value;
                }
            }
        }
        void Finalize() override {
            ConsoleReporter::Finalize();
            for (const int n : {1, 2, 4}) {
                const auto ours = factors_.find("BM_Physics/" + std::to_string(n) + "");
                const auto peer = factors_.find("BM_Physics_MujocoPeer/" + std::to_string(n) + "");
                if (ours != factors_.end() && peer != factors_.end() && peer->second > 0.0) {
                    std::printf("robots %d: World %.1fx real time, bare mj_step %.1fx, ratio World/MuJoCo %.2f\n",
                                n,
                                ours->second,
                                peer->second,
                                ours->second / peer->second);
                }
            }
        }

    private:
        std::map<std::string, double> factors_;
    };

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
