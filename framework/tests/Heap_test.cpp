// SPDX-License-Identifier: MIT
#include "kestrel/framework/Heap.hpp"

#include <cstdlib>
#include <memory>

#include <gtest/gtest.h>

using kestrel::heap_allocated_bytes;
using kestrel::heap_allocator;

// KESTREL_HEAP is the allocator CMake linked into this test (cmake/Kestrel.cmake, kestrel_link_heap)
TEST(Heap, TheLinkedAllocatorIsTheOneInUse) {
    EXPECT_EQ(heap_allocator(), KESTREL_HEAP);
}

TEST(Heap, MallocAndNewGoThroughTheLinkedAllocator) {
    const auto before = heap_allocated_bytes();
    if (heap_allocator() == "system") {
        EXPECT_FALSE(before.has_value());
        return;
    }
    ASSERT_TRUE(before.has_value());
    constexpr std::size_t BYTES = 4 << 20;
    void* block                 = std::malloc(BYTES);
    ASSERT_NE(block, nullptr);
    const auto with_malloc = heap_allocated_bytes();
    std::free(block);
    auto array          = std::make_unique<char[]>(BYTES);
    const auto with_new = heap_allocated_bytes();
    array.reset();
    ASSERT_TRUE(with_malloc.has_value() && with_new.has_value());
    EXPECT_GE(*with_malloc, *before + BYTES) << "malloc did not reach tcmalloc";
    EXPECT_GE(*with_new, *before + BYTES) << "operator new did not reach tcmalloc";
}
