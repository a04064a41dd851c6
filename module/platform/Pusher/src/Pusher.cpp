// SPDX-License-Identifier: MIT
#include "Pusher.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "kestrel/message/platform.hpp"

namespace kestrel::module::platform {

    struct Pusher::State {
        State(sim::World& w, int r) : world(w), robot(r) {}
        sim::World& world;
        int robot;
        std::vector<Push> pending;  ///< oldest first
    };

    Pusher::Pusher(Environment environment, sim::World& world, int robot)
        : Reactor(std::move(environment)), state_(std::make_shared<State>(world, robot)) {
        if (robot < 0 || robot >= world.robot_count()) {
            throw std::out_of_range("Pusher: the world has no robot " + std::to_string(robot));
        }
        auto state = state_;
        on<Trigger<Push>>().then("push", [state](const Push& push) {
            state->pending.push_back(push);
            std::stable_sort(
                state->pending.begin(), state->pending.end(), [](const Push& a, const Push& b) { return a.at < b.at; });
        });
        // pushes start on the sensor clock, which the lock-step keeps equal to physics time
        on<Trigger<message::platform::RawSensors>>().then(
            "start pushes", [this, state](const message::platform::RawSensors& raw) {
                while (!state->pending.empty() && state->pending.front().at <= raw.timestamp) {
                    const Push p = state->pending.front();
                    state->pending.erase(state->pending.begin());
                    try {
                        state->world.push(state->robot, p.force_f, p.duration);
                    } catch (const std::exception& e) {
                        log<ERROR>("push refused:", e.what());
                        continue;
                    }
                    log<INFO>("push",
                              p.force_f.norm(),
                              "N for",
                              p.duration,
                              "s, impulse",
                              p.force_f.norm() * p.duration,
                              "N s, at",
                              std::chrono::duration<double>(raw.timestamp.time_since_epoch()).count(),
                              "s");
                }
            });
    }

}  // namespace kestrel::module::platform
