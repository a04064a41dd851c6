// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kestrel::director {

    /// Introspection of the Director: every group, provider and live task, so a person can see why a behaviour
    /// runs or waits. Emitted by the Director on every change; `to_string` renders it as text.
    struct DirectorState {
        /// One provider of a group.
        struct Provider {
            std::uint32_t id = 0;
            std::string name;
            std::string kind;  ///< "provide", "start" or "stop"
            bool enabled = true;
            bool active  = false;              ///< the group's active provider
            std::vector<std::string> whens;    ///< e.g. "Stability == STANDING(2) [false]"
            std::vector<std::string> causing;  ///< e.g. "Stability = 2"
            std::vector<std::string> needs;    ///< group type names
        };
        /// One task instance.
        struct Task {
            std::uint64_t id = 0;
            std::string type;
            std::string name;
            std::string requester;  ///< requesting group type name, "root" for root tasks
            int priority  = 0;
            bool optional = false;
            std::string status;                 ///< "running", "queued" (watching) or "dying"
            std::vector<std::string> watching;  ///< groups whose changes re-evaluate it
        };
        /// One provider group (all providers of one task type).
        struct Group {
            std::string type;
            bool root = false;  ///< virtual root group of a root task type
            std::vector<Provider> providers;
            std::uint64_t active_task     = 0;  ///< 0: none
            std::uint32_t active_provider = 0;  ///< 0: none
            bool done                     = false;
            std::string failure;                    ///< with done: why the task failed (empty: it succeeded)
            std::uint64_t pushing_task    = 0;      ///< task pushing this group, 0: none
            std::uint32_t pushed_provider = 0;      ///< provider the push redirects to
            bool waiting                  = false;  ///< a Wait is scheduled
            std::vector<std::uint64_t> subtasks;    ///< the group's current pack
            std::vector<std::uint64_t> watchers;    ///< tasks that want this group but do not hold it
        };
        /// Latest value of each state type seen.
        struct StateValue {
            std::string type;
            int value = 0;
        };

        std::uint64_t version = 0;
        std::vector<Group> groups;
        std::vector<Task> tasks;
        std::vector<StateValue> states;
    };

    /// Readable multi-line dump: groups with providers, active/queued/pushed tasks, priorities and done flags.
    std::string to_string(const DirectorState& state);

}  // namespace kestrel::director
