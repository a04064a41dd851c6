// SPDX-License-Identifier: MIT
// Runtime benchmarks: emit->callback latency (inline and queued), throughput on one worker, zero-copy hand-off of a
// 6 MB image, and the cost of a With<> lookup. NUClear is not packaged for Debian, so its figures (from the issue)
// are quoted in docs/benchmarks.md rather than measured here; the peer measured in the same run is a bare
// mutex-guarded queue passing the same messages, the floor any runtime sits on, and the ratio is printed at the
// end. `./b bench framework` runs this program twice: on the build's heap (tcmalloc) and on glibc's malloc.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "kestrel/framework/Heap.hpp"
#include "kestrel/framework/Reactor.hpp"

using namespace kestrel;

namespace {

    /// 64-byte message carrying its emit time
    struct Msg64 {
        std::int64_t sent_ns = 0;
        std::array<std::int64_t, 7> payload{};
    };
    static_assert(sizeof(Msg64) == 64);
    struct Other {
        double value = 1.0;
    };
    /// pixels left uninitialised so making an image does not sweep the caches before the timed emit
    struct Image {
        std::unique_ptr<std::uint8_t[]> pixels;  // NOLINT(cppcoreguidelines-avoid-c-arrays)
        std::size_t bytes = 0;
    };

    std::int64_t steady_ns() {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
    }

    void percentiles(benchmark::State& state, std::vector<std::int64_t>& samples) {
        if (samples.empty()) {
            return;
        }
        std::sort(samples.begin(), samples.end());
        state.counters["p50_ns"] = static_cast<double>(samples[samples.size() / 2]);
        state.counters["p99_ns"] = static_cast<double>(samples[samples.size() * 99 / 100]);
    }

    class Sink : public Reactor {
    public:
        explicit Sink(Environment env) : Reactor(std::move(env)) {
            on<Trigger<Msg64>>().then([this](const Msg64& m) {
                last_latency = steady_ns() - m.sent_ns;
                received.fetch_add(1, std::memory_order_release);
            });
        }
        std::int64_t last_latency = 0;
        std::atomic<std::uint64_t> received{0};
    };

    class SinkWith : public Reactor {
    public:
        explicit SinkWith(Environment env, bool with) : Reactor(std::move(env)) {
            if (with) {
                on<Trigger<Msg64>, With<Other>>().then([this](const Msg64& m, const Other& o) {
                    sum += m.payload[0] + static_cast<std::int64_t>(o.value);
                });
            } else {
                on<Trigger<Msg64>>().then([this](const Msg64& m) { sum += m.payload[0]; });
            }
        }
        std::int64_t sum = 0;
    };

    /// what a threaded benchmark's worker does when it runs out of work (range(0): spin budget in microseconds)
    std::string spin_label(std::int64_t spin_us) {
        const PowerPlant::Options defaults;
        std::string label =
            spin_us > 0 ? "worker spins " + std::to_string(spin_us) + " us before sleeping" : "worker sleeps at once";
        if (spin_us == defaults.spin.count()) {
            label += " (default)";
        }
        return label;
    }

    /// the machine's state, for reading the cross-core figures below: the one-way time for a cache line written on
    /// one core to be seen on the other (two threads pass a counter back and forth). On the reference VM it moves
    /// between about 50 and 230 ns from hour to hour, and every cross-core figure moves with it
    void BM_CoreToCoreLine(benchmark::State& state) {
        alignas(64) std::atomic<std::int64_t> turn{0};
        std::atomic<bool> stop{false};
        std::thread echo([&] {
            std::int64_t next = 1;
            while (!stop.load(std::memory_order_relaxed)) {
                if (turn.load(std::memory_order_acquire) == next) {
                    turn.store(next + 1, std::memory_order_release);
                    next += 2;
                }
            }
        });
        std::int64_t mine = 0;
        const auto t0     = steady_ns();
        for (auto _ : state) {
            turn.store(mine + 1, std::memory_order_release);
            mine += 2;
            while (turn.load(std::memory_order_acquire) != mine) {
            }
        }
        const auto t1 = steady_ns();
        stop.store(true, std::memory_order_relaxed);
        echo.join();
        state.counters["one_way_ns"] = static_cast<double>(t1 - t0) / (2.0 * static_cast<double>(state.iterations()));
        state.SetLabel("machine state: cache line, core to core");
    }
    BENCHMARK(BM_CoreToCoreLine)->UseRealTime();

    /// inline emit -> callback on the same thread; per-emit latency percentiles
    void BM_InlineEmitToCallback(benchmark::State& state) {
        PowerPlant::Options options = PowerPlant::stepped();
        options.statistics          = state.range(0) != 0;
        PowerPlant plant(options);
        auto& sink = plant.install<Sink>();
        plant.start();
        std::vector<std::int64_t> samples;
        samples.reserve(1 << 20);
        for (auto _ : state) {
            auto m     = std::make_unique<Msg64>();
            m->sent_ns = steady_ns();
            plant.emit<Scope::INLINE>(std::move(m));
            if (samples.size() < samples.capacity()) {
                samples.push_back(sink.last_latency);
            }
        }
        percentiles(state, samples);
        state.SetLabel(options.statistics ? "statistics on" : "statistics off");
    }
    BENCHMARK(BM_InlineEmitToCallback)->Arg(1)->Arg(0);

    /// a threaded plant with `threads` workers that spin `spin_us` before sleeping and one R, started on its own
    /// thread and shut down at the end of the scope
    template <typename R>
    struct Started {
        Started(int threads, std::int64_t spin_us)
            : plant(options(threads, spin_us)), reactor(plant.install<R>()), runner([this] { plant.start(); }) {
            while (!plant.running()) {
                std::this_thread::yield();
            }
        }
        ~Started() {
            plant.shutdown();
            runner.join();
        }
        Started(const Started&)            = delete;
        Started& operator=(const Started&) = delete;
        static PowerPlant::Options options(int threads, std::int64_t spin_us) {
            PowerPlant::Options o;
            o.threads = threads;
            o.spin    = std::chrono::microseconds(spin_us);
            return o;
        }
        PowerPlant plant;
        R& reactor;
        std::thread runner;
    };

    /// LOCAL emit from another thread -> callback on a one-worker threaded plant, one message in flight at a time
    void BM_QueuedEmitToCallback(benchmark::State& state) {
        Started<Sink> running(1, state.range(0));
        PowerPlant& plant = running.plant;
        Sink& sink        = running.reactor;
        std::vector<std::int64_t> samples;
        samples.reserve(1 << 20);
        std::uint64_t expected = 0;
        for (auto _ : state) {
            auto m     = std::make_unique<Msg64>();
            m->sent_ns = steady_ns();
            plant.emit(std::move(m));
            ++expected;
            while (sink.received.load(std::memory_order_acquire) != expected) {
            }
            if (samples.size() < samples.capacity()) {
                samples.push_back(sink.last_latency);
            }
        }
        percentiles(state, samples);
        state.SetLabel(spin_label(state.range(0)));
    }
    BENCHMARK(BM_QueuedEmitToCallback)->Arg(20)->Arg(0)->UseRealTime();

    /// messages per second end to end: one producer thread, one worker that spins range(0) us before sleeping
    void BM_Throughput(benchmark::State& state) {
        Started<Sink> running(1, state.range(0));
        PowerPlant& plant             = running.plant;
        Sink& sink                    = running.reactor;
        constexpr std::uint64_t BATCH = 10000;
        std::uint64_t expected        = 0;
        for (auto _ : state) {
            for (std::uint64_t i = 0; i < BATCH; ++i) {
                plant.emit(std::make_unique<Msg64>());
            }
            expected += BATCH;
            while (sink.received.load(std::memory_order_acquire) != expected) {
                std::this_thread::yield();
            }
        }
        state.SetItemsProcessed(static_cast<std::int64_t>(expected));
        state.SetLabel(spin_label(state.range(0)));
    }
    BENCHMARK(BM_Throughput)->Arg(20)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

    /// the single-thread share of BM_Throughput: on a stepped plant, emit 10,000 queued messages (timed as
    /// emit_ns per message), then run them on the same thread (run_ns per message); no core-to-core traffic
    void BM_SteppedEmitThenRun(benchmark::State& state) {
        PowerPlant plant(PowerPlant::stepped());
        auto& sink = plant.install<Sink>();
        plant.start();
        constexpr int BATCH  = 10000;
        std::int64_t emit_ns = 0, run_ns = 0;
        for (auto _ : state) {
            const auto t0 = steady_ns();
            for (int i = 0; i < BATCH; ++i) {
                plant.emit(std::make_unique<Msg64>());
            }
            const auto t1 = steady_ns();
            plant.run_until_idle();
            const auto t2 = steady_ns();
            emit_ns += t1 - t0;
            run_ns += t2 - t1;
        }
        if (sink.received.load() != static_cast<std::uint64_t>(state.iterations()) * BATCH) {
            state.SkipWithError("not every message ran");
        }
        const auto messages       = static_cast<double>(state.iterations()) * BATCH;
        state.counters["emit_ns"] = static_cast<double>(emit_ns) / messages;
        state.counters["run_ns"]  = static_cast<double>(run_ns) / messages;
        state.SetItemsProcessed(static_cast<std::int64_t>(messages));
        state.SetLabel("stepped plant, one thread");
    }
    BENCHMARK(BM_SteppedEmitThenRun)->Unit(benchmark::kMillisecond);

    /// the peer of BM_Throughput: the same messages (a unique_ptr made shared, the latest one kept as the store
    /// keeps it, freed on the consumer's thread) passed through a mutex-guarded vector that one consumer thread
    /// swaps out and runs with Sink's callback body (its clock read, latency and counter); no reactions,
    /// priorities, statistics or sleeping, so it is the floor under any runtime
    void BM_BareQueue(benchmark::State& state) {
        std::mutex mutex;
        std::vector<std::shared_ptr<const Msg64>> queue;
        std::atomic<bool> stop{false};
        std::atomic<std::uint64_t> received{0};
        std::int64_t last_latency = 0;
        std::thread consumer([&] {
            std::vector<std::shared_ptr<const Msg64>> taken;
            while (!stop.load(std::memory_order_relaxed)) {
                {
                    const std::lock_guard lock(mutex);
                    taken.swap(queue);
                }
                for (const auto& m : taken) {
                    last_latency = steady_ns() - m->sent_ns;
                    received.fetch_add(1, std::memory_order_release);
                }
                if (taken.empty()) {
                    std::this_thread::yield();
                }
                taken.clear();
            }
        });
        constexpr std::uint64_t BATCH = 10000;
        std::uint64_t expected        = 0;
        std::shared_ptr<const Msg64> latest;
        for (auto _ : state) {
            for (std::uint64_t i = 0; i < BATCH; ++i) {
                std::shared_ptr<const Msg64> m(std::make_unique<Msg64>());
                latest = m;
                const std::lock_guard lock(mutex);
                queue.push_back(std::move(m));
            }
            expected += BATCH;
            while (received.load(std::memory_order_acquire) != expected) {
                std::this_thread::yield();
            }
        }
        stop.store(true, std::memory_order_relaxed);
        consumer.join();
        benchmark::DoNotOptimize(last_latency);
        state.SetItemsProcessed(static_cast<std::int64_t>(expected));
        state.SetLabel("peer: mutex + vector, one consumer");
    }
    BENCHMARK(BM_BareQueue)->UseRealTime()->Unit(benchmark::kMillisecond);

    struct Backlogged {
        int value = 0;
    };
    struct OneAtATime {};
    /// a Sync reaction whose first task holds its group until released, and a plain reaction on the same message
    class SyncBacklog : public Reactor {
    public:
        explicit SyncBacklog(Environment env) : Reactor(std::move(env)) {
            on<Trigger<Backlogged>, Sync<OneAtATime>>().then([this] {
                while (!released.load(std::memory_order_acquire)) {
                    std::this_thread::yield();
                }
                synced.fetch_add(1, std::memory_order_release);
            });
            on<Trigger<Backlogged>>().then([this] { plain.fetch_add(1, std::memory_order_release); });
        }
        std::atomic<bool> released{false};
        std::atomic<long> synced{0};
        std::atomic<long> plain{0};
    };

    /// two workers; range(0) messages, each making a Sync task and a plain one, while the first Sync task holds
    /// its group: timed until every plain task ran, so they had to get past up to range(0) waiting Sync tasks
    void BM_SyncBacklog(benchmark::State& state) {
        const auto n = static_cast<long>(state.range(0));
        for (auto _ : state) {
            state.PauseTiming();
            std::optional<Started<SyncBacklog>> running;
            running.emplace(2, PowerPlant::Options{}.spin.count());
            SyncBacklog& reactor = running->reactor;
            state.ResumeTiming();
            for (long i = 0; i < n; ++i) {
                running->plant.emit(std::make_unique<Backlogged>());
            }
            while (reactor.plain.load(std::memory_order_acquire) != n) {
                std::this_thread::yield();
            }
            state.PauseTiming();
            reactor.released.store(true, std::memory_order_release);
            while (reactor.synced.load(std::memory_order_acquire) != n) {
                std::this_thread::yield();
            }
            running.reset();
            state.ResumeTiming();
        }
        state.SetItemsProcessed(state.iterations() * n);
        state.SetLabel("plain tasks past waiting Sync tasks, 2 workers");
    }
    BENCHMARK(BM_SyncBacklog)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

    /// hand-off of an image of range(0) bytes, inline emit -> callback: time must not depend on size (the image is
    /// shared, never copied). Manual timing of the emit alone: images are made and freed outside it.
    void BM_ImageHandOff(benchmark::State& state) {
        PowerPlant plant(PowerPlant::stepped());
        struct Viewer : Reactor {
            explicit Viewer(Environment env) : Reactor(std::move(env)) {
                on<Trigger<Image>>().then(
                    [this](std::shared_ptr<const Image> image) { kept.push_back(std::move(image)); });
            }
            std::vector<std::shared_ptr<const Image>> kept;
        };
        auto& viewer = plant.install<Viewer>();
        plant.start();
        const auto bytes = static_cast<std::size_t>(state.range(0));
        std::vector<std::unique_ptr<Image>> ready;
        std::shared_ptr<const Image> held;  // the store's latest, so replacing it frees nothing inside the timing
        for (auto _ : state) {
            if (ready.empty()) {
                held = plant.get<Image>();
                viewer.kept.clear();
                for (int i = 0; i < 32; ++i) {
                    ready.push_back(
                        std::make_unique<Image>(Image{std::make_unique_for_overwrite<std::uint8_t[]>(bytes), bytes}));
                }
            }
            auto image = std::move(ready.back());
            ready.pop_back();
            const std::uint8_t* where = image->pixels.get();
            const auto t0             = std::chrono::steady_clock::now();
            plant.emit<Scope::INLINE>(std::move(image));
            const auto t1 = std::chrono::steady_clock::now();
            if (viewer.kept.back()->pixels.get() != where) {
                state.SkipWithError("the image was copied");
            }
            state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
        }
        state.SetLabel(std::to_string(bytes) + " bytes");
    }
    BENCHMARK(BM_ImageHandOff)->Arg(64)->Arg(600 * 1024)->Arg(6 * 1024 * 1024)->UseManualTime()->Iterations(3200);

    /// inline emit with and without a With<> co-datum: the difference is the cost of the lookup
    void BM_WithLookup(benchmark::State& state) {
        PowerPlant plant(PowerPlant::stepped());
        plant.install<SinkWith>(state.range(0) != 0);
        plant.start();
        plant.emit<Scope::INLINE>(std::make_unique<Other>());
        for (auto _ : state) {
            plant.emit<Scope::INLINE>(std::make_unique<Msg64>());
        }
        state.SetLabel(state.range(0) != 0 ? "Trigger<Msg64>, With<Other>" : "Trigger<Msg64>");
    }
    BENCHMARK(BM_WithLookup)->Arg(0)->Arg(1);

    /// console output as usual, plus each benchmark's messages per second for the ratio printed at the end
    class RatioReporter : public benchmark::ConsoleReporter {
    public:
        void ReportRuns(const std::vector<Run>& runs) override {
            ConsoleReporter::ReportRuns(runs);
            for (const auto& r : runs) {
                // single runs, or the median of repetitions (--benchmark_repetitions)
                const bool usable = r.run_type == Run::RT_Iteration || r.aggregate_name == "median";
                const auto rate   = r.counters.find("items_per_second");
                if (usable && rate != r.counters.end()) {
                    per_second[r.run_name.str()] = rate->second.value;
                }
            }
        }
        std::map<std::string, double> per_second;
    };

}  // namespace

int main(int argc, char** argv) {
    benchmark::AddCustomContext("heap", std::string(heap_allocator()));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    const auto peer = reporter.per_second.find("BM_BareQueue/real_time");
    if (peer == reporter.per_second.end() || peer->second <= 0.0) {
        return 0;
    }
    std::printf("\nend-to-end throughput against the bare queue (%s heap; < 1: the runtime is slower)\n",
                std::string(heap_allocator()).c_str());
    for (const auto& [name, rate] : reporter.per_second) {
        if (name.starts_with("BM_Throughput/")) {
            std::printf("  %-26s / BM_BareQueue = %.3f  (%.3f M/s against %.3f M/s)\n",
                        name.c_str(),
                        rate / peer->second,
                        rate / 1e6,
                        peer->second / 1e6);
        }
    }
    return 0;
}
