// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string_view>

namespace kestrel::message::behaviour {

    /// How stable the robot is; an int-convertible state message for the Director's When/Causing. Ordered so that
    /// `>= DYNAMIC` means "on its feet": FALLEN < FALLING < DYNAMIC (walking) < STATIC < STANDING (still, both
    /// feet down).
    struct Stability {
        enum Value : std::uint8_t { UNKNOWN = 0, FALLEN = 1, FALLING = 2, DYNAMIC = 3, STATIC = 4, STANDING = 5 };
        Value value = UNKNOWN;

        constexpr Stability() = default;
        constexpr Stability(Value v) : value(v) {}        // NOLINT(google-explicit-constructor): a smart enum
        constexpr operator int() const { return value; }  // NOLINT(google-explicit-constructor)
    };

    [[nodiscard]] constexpr std::string_view to_string(Stability s) {
        switch (s.value) {
            case Stability::UNKNOWN:
                return "UNKNOWN";
            case Stability::FALLEN:
                return "FALLEN";
            case Stability::FALLING:
                return "FALLING";
            case Stability::DYNAMIC:
                return "DYNAMIC";
            case Stability::STATIC:
                return "STATIC";
            case Stability::STANDING:
                return "STANDING";
        }
        return "?";
    }

}  // namespace kestrel::message::behaviour
