// SPDX-License-Identifier: MIT
// DataStore: entries made once and found again (in and beyond the lock-free index, from several threads);
// copy-on-write reaction lists.
#include "DataStore.hpp"

#include <array>
#include <memory>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "kestrel/framework/PowerPlant.hpp"

using kestrel::PowerPlant;
using kestrel::Reaction;
using kestrel::TypeKey;
using kestrel::detail::DataStore;
using kestrel::detail::ReactionListPtr;
using kestrel::detail::with_added;
using kestrel::detail::with_removed;

namespace {
    /// far more keys than the index has slots, so many of them live only in the map
    constexpr std::size_t KEYS = 4 * DataStore::SLOTS;
    std::array<char, KEYS> key_storage{};
    TypeKey key(std::size_t i) {
        return &key_storage.at(i);
    }
}  // namespace

TEST(DataStore, AnEntryIsMadeOnceAndFoundAgain) {
    DataStore store;
    EXPECT_EQ(store.find(key(0)), nullptr);
    DataStore::Entry& first = store.entry(key(0));
    EXPECT_EQ(&store.entry(key(0)), &first);
    EXPECT_EQ(store.find(key(0)), &first);
    EXPECT_NE(&store.entry(key(1)), &first);
    EXPECT_EQ(store.find(key(2)), nullptr);
}

TEST(DataStore, TypesBeyondTheIndexAreFoundThroughTheMap) {
    DataStore store;
    std::vector<DataStore::Entry*> entries;
    for (std::size_t i = 0; i < KEYS; ++i) {
        entries.push_back(&store.entry(key(i)));
        entries.back()->latest = std::make_shared<const std::size_t>(i);
    }
    EXPECT_EQ(std::set<DataStore::Entry*>(entries.begin(), entries.end()).size(), KEYS);
    for (std::size_t i = 0; i < KEYS; ++i) {
        ASSERT_EQ(store.find(key(i)), entries[i]) << "key " << i;
        EXPECT_EQ(*std::static_pointer_cast<const std::size_t>(store.find(key(i))->latest), i);
    }
}

TEST(DataStore, ThreadsMakingTheSameTypesShareOneEntryEach) {
    DataStore store;
    constexpr int THREADS       = 4;
    constexpr std::size_t TYPES = 600;  // in the index and beyond it
    std::array<std::vector<DataStore::Entry*>, THREADS> seen;
    std::vector<std::thread> threads;
    for (int t = 0; t < THREADS; ++t) {
        threads.emplace_back([&, t] {
            for (std::size_t i = 0; i < TYPES; ++i) {
                seen.at(t).push_back(&store.entry(key((i * 7 + t) % TYPES)));  // each thread in its own order
            }
        });
    }
    for (auto& t : threads) {
        t.join();
    }
    for (std::size_t i = 0; i < TYPES; ++i) {
        DataStore::Entry* const expected = store.find(key(i));
        ASSERT_NE(expected, nullptr);
        for (int t = 0; t < THREADS; ++t) {
            EXPECT_EQ(seen.at(t).at(i), store.find(key((i * 7 + t) % TYPES)));
        }
    }
}

TEST(DataStore, ReactionListsAreCopiedOnWrite) {
    PowerPlant plant(PowerPlant::stepped());
    auto a = std::make_shared<Reaction>(plant, nullptr, 1, "a", "A");
    auto b = std::make_shared<Reaction>(plant, nullptr, 2, "b", "B");
    const ReactionListPtr none;
    const ReactionListPtr one = with_added(none, a);
    const ReactionListPtr two = with_added(one, b);
    ASSERT_EQ(one->size(), 1U);
    ASSERT_EQ(two->size(), 2U);
    EXPECT_EQ((*two)[0], a);
    EXPECT_EQ((*two)[1], b);
    const ReactionListPtr without_a = with_removed(two, a.get());
    ASSERT_EQ(without_a->size(), 1U);
    EXPECT_EQ((*without_a)[0], b);
    EXPECT_EQ(two->size(), 2U) << "a reader's snapshot does not change";
    EXPECT_EQ(with_removed(none, a.get()), nullptr);
}
