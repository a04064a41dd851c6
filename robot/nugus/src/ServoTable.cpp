// SPDX-License-Identifier: MIT
#include "kestrel/nugus/ServoTable.hpp"

namespace kestrel::nugus {

    std::optional<ServoID> servo_id_from_name(std::string_view name) {
        // linear search: 20 rows, called at configuration time only
        for (const auto& row : SERVO_TABLE) {
            if (row.name == name) {
                return row.id;
            }
        }
        return std::nullopt;
    }

    std::optional<ServoID> servo_id_from_joint(std::string_view joint) {
        for (const auto& row : SERVO_TABLE) {
            if (row.joint == joint) {
                return row.id;
            }
        }
        return std::nullopt;
    }

    std::array<double, SERVO_COUNT> mirror_positions(const std::array<double, SERVO_COUNT>& q) {
        // each servo takes its partner's angle, sign-flipped for yaw and roll joints
        std::array<double, SERVO_COUNT> mirrored{};
        for (const auto& row : SERVO_TABLE) {
            mirrored[index(row.mirror)] = row.mirror_sign * q[index(row.id)];
        }
        return mirrored;
    }

}  // namespace kestrel::nugus
