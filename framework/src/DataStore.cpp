// SPDX-License-Identifier: MIT
// DataStore: finding and making type entries through the lock-free index; copy-on-write reaction lists.
#include "DataStore.hpp"

#include <cstdint>
#include <mutex>

namespace kestrel::detail {

    ReactionListPtr with_added(const ReactionListPtr& list, const std::shared_ptr<Reaction>& reaction) {
        auto copy = list ? std::make_shared<ReactionList>(*list) : std::make_shared<ReactionList>();
        copy->push_back(reaction);
        return copy;
    }

    ReactionListPtr with_removed(const ReactionListPtr& list, const Reaction* reaction) {
        if (!list) {
            return list;
        }
        auto copy = std::make_shared<ReactionList>();
        for (const auto& each : *list) {
            if (each.get() != reaction) {
                copy->push_back(each);
            }
        }
        return copy;
    }

    std::size_t DataStore::slot_of(TypeKey type) {
        const auto bits = reinterpret_cast<std::uintptr_t>(type);  // NOLINT: hashing an address
        return static_cast<std::size_t>((bits >> 3U) * 0x9E3779B97F4A7C15ULL >> 40U) & (SLOTS - 1);
    }

    DataStore::Entry* DataStore::find(TypeKey type) const {
        // the index first: an empty slot ends the probe (slots are claimed in order and never freed)
        const std::size_t home = slot_of(type);
        for (std::size_t i = 0; i < PROBE; ++i) {
            const Slot& slot  = slots_[(home + i) & (SLOTS - 1)];
            const TypeKey key = slot.key.load(std::memory_order_acquire);
            if (key == type) {
                return slot.entry.load(std::memory_order_relaxed);
            }
            if (key == nullptr) {
                break;
            }
        }
        // a type the index could not hold, or one not made yet
        const std::shared_lock lock(types_mutex_);
        auto it = types_.find(type);
        return it == types_.end() ? nullptr : it->second.get();
    }

    DataStore::Entry& DataStore::entry(TypeKey type) {
        if (Entry* e = find(type)) {
            return *e;
        }
        const std::unique_lock lock(types_mutex_);
        auto& owned = types_[type];
        if (!owned) {
            owned = std::make_unique<Entry>();
            // index it (under the lock, so slots are claimed one at a time)
            const std::size_t home = slot_of(type);
            for (std::size_t i = 0; i < PROBE; ++i) {
                Slot& s = slots_[(home + i) & (SLOTS - 1)];
                if (s.key.load(std::memory_order_relaxed) == nullptr) {
                    s.entry.store(owned.get(), std::memory_order_relaxed);
                    s.key.store(type, std::memory_order_release);
                    break;
                }
            }
        }
        return *owned;
    }

}  // namespace kestrel::detail
