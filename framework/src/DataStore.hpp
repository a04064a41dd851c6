// SPDX-License-Identifier: MIT
// DataStore: the plant's latest value per message type and the reactions each type triggers.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <shared_mutex>
#include <unordered_map>
#include <vector>

#include "BriefLock.hpp"
#include "kestrel/framework/Reaction.hpp"

namespace kestrel::detail {

    using ReactionList = std::vector<std::shared_ptr<Reaction>>;
    /// Reaction lists are read on every emit and copied on write: a reader keeps its snapshot without a lock.
    using ReactionListPtr = std::shared_ptr<const ReactionList>;

    /// A copy of `list` (null: empty) with `reaction` appended.
    [[nodiscard]] ReactionListPtr with_added(const ReactionListPtr& list, const std::shared_ptr<Reaction>& reaction);
    /// A copy of `list` without `reaction` (null stays null).
    [[nodiscard]] ReactionListPtr with_removed(const ReactionListPtr& list, const Reaction* reaction);

    /// One entry per message type, made on first use and never removed, so a pointer to an entry stays valid for
    /// the store's life. A lock-free open-addressing index in front of the map serves every emit (a reader-writer
    /// lock costs two atomic updates per emit); types beyond its probe range use the map.
    class DataStore {
    public:
        /// What the store keeps for one type; `latest` and `reactions` are read and written under `mutex`.
        struct Entry {
            mutable BriefLock mutex;  ///< (one per emit: a std::mutex's locked unlock would wait for the emit's stores)
            std::shared_ptr<const void> latest;
            ReactionListPtr reactions;
        };

        /// The entry of `type`, or null if the type was never emitted or bound. Thread-safe.
        [[nodiscard]] Entry* find(TypeKey type) const;
        /// The entry of `type`, made if it does not exist yet. Thread-safe.
        Entry& entry(TypeKey type);

        static constexpr std::size_t SLOTS = 512;  ///< index slots (a power of two)
        static constexpr std::size_t PROBE = 8;    ///< slots an index lookup tries before it falls back to the map

    private:
        struct Slot {
            std::atomic<TypeKey> key{nullptr};
            std::atomic<Entry*> entry{nullptr};  ///< written before key
        };
        static std::size_t slot_of(TypeKey type);

        mutable std::shared_mutex types_mutex_;  ///< guards types_ (the index is lock-free)
        std::unordered_map<TypeKey, std::unique_ptr<Entry>> types_;
        std::array<Slot, SLOTS> slots_;
    };

}  // namespace kestrel::detail
