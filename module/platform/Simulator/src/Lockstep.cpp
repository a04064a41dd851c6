// SPDX-License-Identifier: MIT
#include "Lockstep.hpp"

#include <cmath>
#include <stdexcept>

namespace kestrel::module::platform {

    Clock::time_point Lockstep::to_clock(double seconds) {
        return Clock::time_point(Clock::duration(std::llround(seconds * 1e9)));
    }

    void Lockstep::add(PowerPlant& plant) {
        if (plant.mode() != PowerPlant::Mode::STEPPED) {
            throw std::invalid_argument("Lockstep: a plant must run in STEPPED mode to follow physics time");
        }
        plants_.push_back(&plant);
    }

    void Lockstep::step() {
        // controllers see the state at the world's time and set targets before physics moves on
        const Clock::time_point now = to_clock(world_.time());
        for (PowerPlant* plant : plants_) {
            plant->advance_to(now);
        }
        world_.step();
    }

}  // namespace kestrel::module::platform
