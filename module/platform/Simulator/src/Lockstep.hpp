// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "kestrel/framework/Clock.hpp"
#include "kestrel/framework/PowerPlant.hpp"
#include "kestrel/sim/World.hpp"

namespace kestrel::module::platform {

    /// Runs a simulated world and the stepped plants of its robots in lock-step. Each physics step, every plant is
    /// advanced to the world's time (its timers fire: the Simulator reads sensors, controllers run, servo targets
    /// reach the world), then physics steps once. Everything runs on the caller's thread in a fixed order, so a
    /// run is bit-for-bit reproducible.
    class Lockstep {
    public:
        explicit Lockstep(sim::World& world) : world_(world) {}

        /// Adds a plant (STEPPED mode, already started) whose clock follows the world.
        void add(PowerPlant& plant);
        /// One cycle: plants to the world's time, then one physics step.
        void step();
        /// Cycles until `seconds` more simulated time has passed; `after_step` (if set) runs after each cycle.
        template <typename F>
        void run_for(double seconds, F&& after_step) {
            const double end = world_.time() + seconds - 0.5 * world_.description().timestep;
            while (world_.time() < end) {
                step();
                after_step();
            }
        }
        void run_for(double seconds) {
            run_for(seconds, [] {});
        }

        /// Physics time (s) as a plant clock time point (rounded to the nanosecond).
        static Clock::time_point to_clock(double seconds);

    private:
        sim::World& world_;
        std::vector<PowerPlant*> plants_;
    };

}  // namespace kestrel::module::platform
