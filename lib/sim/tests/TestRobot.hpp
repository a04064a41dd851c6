// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <optional>

namespace kestrel::sim::test {

    /// The NUgus URDF: robot/nugus in the tree when it is there, else the shared reference copy; nullopt when
    /// neither exists (tests then skip).
    inline std::optional<std::filesystem::path> nugus_urdf() {
        for (const auto& p : {std::filesystem::path(KESTREL_SOURCE_DIR) / "robot/nugus/nugus.urdf",
                              std::filesystem::path(KESTREL_SHARED_DIR) / "reference/nugus/nugus.urdf"}) {
            if (std::filesystem::exists(p)) {
                return p;
            }
        }
        return std::nullopt;
    }

}  // namespace kestrel::sim::test

#define KESTREL_NUGUS_OR_SKIP(var)                                                                      \
    const auto var##_found = ::kestrel::sim::test::nugus_urdf();                                        \
    if (!var##_found) {                                                                                 \
        GTEST_SKIP() << "no NUgus URDF: neither robot/nugus/nugus.urdf nor ../shared/reference exists"; \
    }                                                                                                   \
    const std::filesystem::path var = *var##_found
