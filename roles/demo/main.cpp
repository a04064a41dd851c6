// SPDX-License-Identifier: MIT
// The runtime demo: a sensor on a timer, a filter, a monitor and a supervisor that ends the run. Everything it
// prints comes through log messages and the console handler.
#include <cmath>
#include <cstdio>
#include <string>

#include "kestrel/framework/Configuration.hpp"
#include "kestrel/framework/ConsoleLogHandler.hpp"
#include "kestrel/framework/Reactor.hpp"

namespace kestrel::demo {

    /// The demo's typed configuration (config/Demo.yaml).
    struct DemoConfig {
        double sensor_rate = 20.0;  // Hz
        double filter_gain = 0.2;   // 1
        double run_time    = 3.0;   // s
    };
    void read(config::Reader& r, DemoConfig& c) {
        r.field("sensor_rate", c.sensor_rate, config::Range{1.0, 1000.0}, "Hz")
            .field("filter_gain", c.filter_gain, config::Range{0.0, 1.0})
            .field("run_time", c.run_time, config::Range{0.1, 60.0}, "s");
    }

    struct Reading {
        Clock::time_point time;
        double value = 0.0;  ///< arbitrary units
    };
    struct Estimate {
        double value = 0.0;
        int samples  = 0;
    };
    struct StopDemo {};

    /// Reads a deterministic "sensor" (a sine with a slow drift) at the configured rate.
    class Sensor : public Reactor {
    public:
        explicit Sensor(Environment env) : Reactor(std::move(env)) {
            on<Configuration<DemoConfig>>("Demo.yaml").then("configure", [this](const DemoConfig& c) {
                period_ =
                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / c.sensor_rate));
                timer_.unbind();
                timer_ = on<Every<>>(period_).then("read sensor", [this] {
                    const double t = Clock::seconds(powerplant.clock().now()) - start_;
                    emit(std::make_unique<Reading>(Reading{powerplant.clock().now(), std::sin(3.0 * t) + 0.1 * t}));
                });
                log<INFO>("sensor at", c.sensor_rate, "Hz");
            });
            on<Startup>().then([this] { start_ = Clock::seconds(powerplant.clock().now()); });
        }

    private:
        Clock::duration period_{};
        ReactionHandle timer_;
        double start_ = 0.0;
    };

    /// A running estimate of the readings; Single so it never piles up behind a slow run.
    class Filter : public Reactor {
    public:
        explicit Filter(Environment env) : Reactor(std::move(env)) {
            on<Configuration<DemoConfig>>("Demo.yaml").then([this](const DemoConfig& c) { gain_ = c.filter_gain; });
            on<Trigger<Reading>, Single>().then("filter", [this](const Reading& r) {
                estimate_.value = estimate_.samples == 0 ? r.value : (1.0 - gain_) * estimate_.value + gain_ * r.value;
                ++estimate_.samples;
                emit(std::make_unique<Estimate>(estimate_));
            });
        }

    private:
        double gain_ = 0.2;
        Estimate estimate_;
    };

    /// Reports the estimate once a second, with the latest raw reading alongside (With<>).
    class Monitor : public Reactor {
    public:
        explicit Monitor(Environment env) : Reactor(std::move(env)) {
            on<Every<1, Per<std::chrono::seconds>>, With<Estimate>, With<Reading>, Priority::LOW>().then(
                "report", [this](const Estimate& e, const Reading& r) {
                    char line[96];
                    std::snprintf(line,
                                  sizeof(line),
                                  "estimate %+.3f after %d samples (latest reading %+.3f)",
                                  e.value,
                                  e.samples,
                                  r.value);
                    log<INFO>(line);
                });
            on<Trigger<Estimate>>().then([this](const Estimate& e) {
                if (e.samples % 25 == 0) {
                    log<DEBUG>("sample", e.samples);  // below the INFO threshold: not even formatted
                }
            });
        }
    };

    /// Starts the clock on the run and stops the plant after the configured time with a delayed emit.
    class Supervisor : public Reactor {
    public:
        explicit Supervisor(Environment env) : Reactor(std::move(env)) {
            on<Configuration<DemoConfig>>("Demo.yaml").then([this](const DemoConfig& c) { run_time_ = c.run_time; });
            on<Startup>().then([this] {
                log<INFO>("demo running for", run_time_, "s of plant time");
                emit<Scope::DELAY>(
                    std::make_unique<StopDemo>(),
                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(run_time_)));
            });
            on<Trigger<StopDemo>>().then("stop", [this] {
                log<INFO>("time is up, shutting down");
                powerplant.shutdown();
            });
            on<Shutdown>().then([this] {
                const auto estimate = powerplant.get<Estimate>();
                log<INFO>("done:", estimate ? estimate->samples : 0, "readings filtered");
            });
        }

    private:
        double run_time_ = 3.0;
    };

}  // namespace kestrel::demo

int main() {
    using namespace kestrel;
    PowerPlant::Options options;
    options.threads = 2;
    PowerPlant plant(options);
    plant.extension<ConfigurationService>().set_layers(ConfigurationLayers{
        std::filesystem::path(KESTREL_SOURCE_DIR) / "roles/demo/config", "", "", "", std::chrono::milliseconds(200)});
    try {
        plant.install<ConsoleLogHandler>();
        plant.install<demo::Sensor>();
        plant.install<demo::Filter>();
        plant.install<demo::Monitor>();
        plant.install<demo::Supervisor>();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "demo: %s\n", e.what());
        return 1;
    }
    plant.start();
    return 0;
}
