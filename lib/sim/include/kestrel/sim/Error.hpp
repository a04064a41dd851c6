// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace kestrel::sim {

    /// Any simulator problem: an unreadable robot file, an impossible world, a MuJoCo compile error, a failed
    /// OpenGL context. what() names the file or element and the cause.
    class Error : public std::runtime_error {
    public:
        explicit Error(const std::string& what) : std::runtime_error(what) {}
    };

}  // namespace kestrel::sim
