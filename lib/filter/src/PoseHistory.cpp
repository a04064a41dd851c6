// SPDX-License-Identifier: MIT
#include "kestrel/filter/PoseHistory.hpp"

namespace kestrel::filter {

    void PoseHistory::push(Time time, const Eigen::Isometry3d& pose) {
        // a time jump backwards (a reset plant clock) makes the old entries meaningless
        if (size_ > 0 && time < entry(size_ - 1).time) {
            clear();
        }
        if (size_ < CAPACITY) {
            ring_[(head_ + size_) % CAPACITY] = Entry{time, pose};
            ++size_;
        } else {
            ring_[head_] = Entry{time, pose};
            head_        = (head_ + 1) % CAPACITY;
        }
    }

    std::optional<Eigen::Isometry3d> PoseHistory::at(Time time) const {
        if (size_ == 0 || time < entry(0).time || time > entry(size_ - 1).time) {
            return std::nullopt;
        }
        // binary search for the first entry at or after the time
        std::size_t lo = 0;
        std::size_t hi = size_ - 1;
        while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2;
            if (entry(mid).time < time) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        const Entry& b = entry(lo);
        if (lo == 0 || b.time == time) {
            return b.pose;
        }
        const Entry& a = entry(lo - 1);
        const double s = static_cast<double>((time - a.time).count()) / static_cast<double>((b.time - a.time).count());
        Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
        H.translation()     = (1.0 - s) * a.pose.translation() + s * b.pose.translation();
        H.linear() =
            Eigen::Quaterniond(a.pose.linear()).slerp(s, Eigen::Quaterniond(b.pose.linear())).toRotationMatrix();
        return H;
    }

}  // namespace kestrel::filter
