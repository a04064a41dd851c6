// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <optional>

#include <Eigen/Geometry>

namespace kestrel::filter {

    /// A fixed-size ring of timestamped poses (e.g. Htw per sensor tick) so later consumers can ask for the pose
    /// at an image's timestamp. Lookup interpolates between the two neighbours (linear translation, slerp
    /// rotation). Never allocates.
    class PoseHistory {
    public:
        static constexpr std::size_t CAPACITY = 256;
        using Time                            = std::chrono::nanoseconds;

        /// Appends a pose; times must not decrease (an older time clears the history first).
        void push(Time time, const Eigen::Isometry3d& pose);
        /// Pose at `time`: interpolated inside the stored span, nullopt outside it or when empty.
        [[nodiscard]] std::optional<Eigen::Isometry3d> at(Time time) const;
        [[nodiscard]] std::size_t size() const { return size_; }
        void clear() { size_ = 0; }

    private:
        struct Entry {
            Time time{};
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        };
        [[nodiscard]] const Entry& entry(std::size_t i) const { return ring_[(head_ + i) % CAPACITY]; }

        std::array<Entry, CAPACITY> ring_{};
        std::size_t head_ = 0;  ///< index of the oldest entry
        std::size_t size_ = 0;
    };

}  // namespace kestrel::filter
