// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <span>

namespace kestrel::director {

    /// One link of a task's ancestor chain: the task and the group that requested it.
    struct ChainLink {
        const void* group  = nullptr;  ///< requesting group (identity only)
        const void* task   = nullptr;  ///< the task (identity only); null for a zombie link
        std::uint32_t type = 0;        ///< task type
        int priority       = 0;
        bool optional      = false;
        bool dying         = false;  ///< scheduled for removal, or a zombie ancestor: anyone beats it
    };

    /// Priority between siblings of one pack: optional loses to non-optional, then the higher number wins; a tie
    /// keeps the incumbent.
    bool direct_wins(int incumbent_priority,
                     bool incumbent_optional,
                     int challenger_priority,
                     bool challenger_optional);

    /// Priority of a challenger against the task currently holding a group, compared at their closest common
    /// ancestor. Both chains run from the root down to the task itself. Rules in order: a task from the same requesting
    /// group (a re-emission) wins; an ancestor beats its descendant; a re-emitted instance of a branch beats the old
    /// one; a dying branch loses; an optional branch (any optional link below the common ancestor) loses to a
    /// non-optional one; otherwise the branch heads' priorities decide and a tie keeps the incumbent.
    bool challenger_wins(std::span<const ChainLink> incumbent, std::span<const ChainLink> challenger);

}  // namespace kestrel::director
