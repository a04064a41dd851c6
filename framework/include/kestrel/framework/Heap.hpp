// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace kestrel {

    /// The heap allocator this process runs on: "tcmalloc" when gperftools' thread-caching malloc has replaced
    /// glibc's (every Kestrel executable links it unless built with KESTREL_ALLOCATOR=system or a sanitizer; see
    /// docs/runtime.md, "Memory"), otherwise "system".
    [[nodiscard]] std::string_view heap_allocator();

    /// Bytes the application holds on the heap, as tcmalloc counts them; empty on the system allocator.
    [[nodiscard]] std::optional<std::size_t> heap_allocated_bytes();

}  // namespace kestrel
