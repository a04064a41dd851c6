// SPDX-License-Identifier: MIT
#include "Lockstep.hpp"

#include <gtest/gtest.h>

#include "kestrel/framework/Reactor.hpp"

namespace kestrel::module::platform {
    namespace {

        using namespace std::chrono_literals;

        // counts its 10 ms timer and remembers the physics time it saw each time
        class Ticker : public Reactor {
        public:
            Ticker(Environment env, const sim::World& world) : Reactor(std::move(env)) {
                on<Every<10, std::chrono::milliseconds>>().then([this, &world] { seen.push_back(world.time()); });
            }
            std::vector<double> seen;
        };

        TEST(Lockstep, PlantClockFollowsPhysics) {
            sim::World world(sim::WorldDescription{});
            PowerPlant plant(PowerPlant::stepped());
            auto& ticker = plant.install<Ticker>(world);
            plant.start();
            Lockstep lockstep(world);
            lockstep.add(plant);
            lockstep.run_for(0.1);
            EXPECT_NEAR(world.time(), 0.1, 1e-12);
            EXPECT_EQ(plant.clock().now(), Lockstep::to_clock(0.098));  // the plant saw the last step's start
            // timers fire when physics reaches their time, never before
            ASSERT_EQ(ticker.seen.size(), 9U);
            for (std::size_t k = 0; k < ticker.seen.size(); ++k) {
                EXPECT_NEAR(ticker.seen[k], 0.01 * static_cast<double>(k + 1), 1e-12);
            }
        }

        TEST(Lockstep, ClockConversionRoundsToNanoseconds) {
            EXPECT_EQ(Lockstep::to_clock(0.010000000000000002), Clock::time_point(10ms));
            EXPECT_EQ(Lockstep::to_clock(1.5), Clock::time_point(1500ms));
        }

        TEST(Lockstep, RefusesAThreadedPlant) {
            sim::World world(sim::WorldDescription{});
            PowerPlant plant;
            Lockstep lockstep(world);
            EXPECT_THROW(lockstep.add(plant), std::invalid_argument);
        }

    }  // namespace
}  // namespace kestrel::module::platform
