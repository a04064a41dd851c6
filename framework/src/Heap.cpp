// SPDX-License-Identifier: MIT
#include "kestrel/framework/Heap.hpp"

#include <dlfcn.h>

namespace kestrel {

    namespace {

        /// tcmalloc's C entry point for its statistics (gperftools' malloc_extension_c.h), looked up at run time so
        /// the framework does not depend on which allocator an executable links
        using NumericProperty = int (*)(const char* name, std::size_t* value);

        NumericProperty numeric_property() {
            // reinterpret_cast is the only way from dlsym's void* to a function pointer (POSIX guarantees it works)
            return reinterpret_cast<NumericProperty>(dlsym(RTLD_DEFAULT, "MallocExtension_GetNumericProperty"));
        }

    }  // namespace

    std::string_view heap_allocator() {
        return dlsym(RTLD_DEFAULT, "tc_malloc") != nullptr ? "tcmalloc" : "system";
    }

    std::optional<std::size_t> heap_allocated_bytes() {
        const NumericProperty property = numeric_property();
        std::size_t bytes              = 0;
        if (property == nullptr || property("generic.current_allocated_bytes", &bytes) == 0) {
            return std::nullopt;
        }
        return bytes;
    }

}  // namespace kestrel
