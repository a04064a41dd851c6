// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace kestrel::sim {

    /// Any simulator problem: an unreadable robot file, an impossible world, a MuJoCo compile error, a failed
    /// OpenGL context, a simulation that became unstable. what() names the file or element and the cause.
    class Error : public std::runtime_error {
    public:
        explicit Error(const std::string& what) : std::runtime_error(what) {}
    };

    /// Receives MuJoCo's warning messages (one line each, without a newline).
    using MujocoMessageSink = std::function<void(const char* message)>;
    /// Routes MuJoCo's warnings to `sink` (for example a PowerPlant's log); an empty sink (the default) prints them
    /// to stderr as "sim: MuJoCo warning: ...". MuJoCo's errors always become sim::Error. Process-wide; the sink is
    /// called under a lock, from the thread that stepped or built the world. Installs Kestrel's MuJoCo handlers
    /// (World does too), so code that calls MuJoCo directly can have them without a World.
    void set_mujoco_message_sink(MujocoMessageSink sink);

}  // namespace kestrel::sim
