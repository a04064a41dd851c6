// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>

#include "kestrel/sim/Error.hpp"

/// MuJoCo's error and warning handlers, and calls into MuJoCo that turn its fatal errors into sim::Error.
namespace kestrel::sim::detail {

    /// Installs Kestrel's handlers for MuJoCo's errors and warnings (once per process): warnings go to the
    /// message sink (kestrel::sim::set_mujoco_message_sink), errors end the guarded call they happen in. With them
    /// installed MuJoCo never writes MUJOCO_LOG.TXT, never prints and never exits.
    void install_mujoco_handlers();

    /// Runs fn(arg) so that a MuJoCo error inside it returns false (the message in last_mujoco_error()) instead of
    /// ending the process. MuJoCo 2.2.2's error handler must not return into MuJoCo; it longjmps back here, the
    /// pattern MuJoCo's own compiler uses in this version. fn must hold no object with a destructor while it calls
    /// MuJoCo (a longjmp skips destructors). A C++ exception from fn passes through.
    bool run_guarded(void (*fn)(void*), void* arg);
    /// The message of the last MuJoCo error on this thread.
    std::string last_mujoco_error();

    /// Calls f() guarded; a MuJoCo error throws sim::Error "<what>: MuJoCo error: <message>". f must only call MuJoCo
    /// functions on existing objects (see run_guarded).
    template <typename F>
    void guarded(const std::string& what, F&& f) {
        install_mujoco_handlers();
        auto* p = &f;
        if (!run_guarded([](void* a) { (*static_cast<decltype(p)>(a))(); }, p)) {
            throw Error(what + ": MuJoCo error: " + last_mujoco_error());
        }
    }

}  // namespace kestrel::sim::detail
