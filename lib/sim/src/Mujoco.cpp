// SPDX-License-Identifier: MIT
#include "Mujoco.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>

#include <mujoco/mujoco.h>

namespace kestrel::sim {

    namespace {

        std::mutex sink_mutex;
        MujocoMessageSink& sink() {
            static MujocoMessageSink s;
            return s;
        }

        // the innermost guarded call of this thread, and the message that ended it
        thread_local std::jmp_buf* active_guard = nullptr;
        thread_local char error_text[1024]      = "";

        void on_warning(const char* message) {
            const std::lock_guard lock(sink_mutex);
            if (sink()) {
                sink()(message);
            } else {
                std::cerr << "sim: MuJoCo warning: " << message << "\n";
            }
        }

        // must not return into MuJoCo: back to the guarded call, or (outside one, a bug of ours) abort with the
        // message rather than MuJoCo's exit that writes MUJOCO_LOG.TXT
        void on_error(const char* message) {
            std::snprintf(error_text, sizeof(error_text), "%s", message);
            if (active_guard != nullptr) {
                std::longjmp(*active_guard, 1);  // NOLINT(cert-err52-cpp): MuJoCo's C code has no other way out
            }
            std::fprintf(stderr, "sim: MuJoCo error outside a guarded call: %s\n", message);
            std::abort();
        }

    }  // namespace

    void set_mujoco_message_sink(MujocoMessageSink message_sink) {
        detail::install_mujoco_handlers();
        const std::lock_guard lock(sink_mutex);
        sink() = std::move(message_sink);
    }

    namespace detail {

        void install_mujoco_handlers() {
            static std::once_flag once;
            std::call_once(once, [] {
                mju_user_error   = on_error;
                mju_user_warning = on_warning;
            });
        }

        bool run_guarded(void (*fn)(void*), void* arg) {
            std::jmp_buf here;
            std::jmp_buf* const previous = active_guard;
            if (setjmp(here) != 0) {  // NOLINT(cert-err52-cpp): see on_error
                active_guard = previous;
                return false;
            }
            active_guard = &here;
            try {
                fn(arg);
            } catch (...) {
                active_guard = previous;
                throw;
            }
            active_guard = previous;
            return true;
        }

        std::string last_mujoco_error() {
            return error_text;
        }

    }  // namespace detail

}  // namespace kestrel::sim
