// SPDX-License-Identifier: MIT
#include "kestrel/script/Script.hpp"

#include <algorithm>
#include <stdexcept>

namespace kestrel::script {

    double Script::duration() const {
        double total = 0.0;
        for (const Frame& f : frames) {
            total += f.duration.count();
        }
        return total;
    }

    Timeline::Timeline(const Script& script, std::span<const double> start_positions, double modifier)
        : servo_count_(start_positions.size()) {
        if (!(modifier > 0.0)) {
            throw std::invalid_argument("script '" + script.name + "': duration modifier must be > 0, got " +
                                        std::to_string(modifier));
        }
        ends_.reserve(script.frames.size());
        goals_.resize(script.frames.size() * servo_count_);

        // walk the frames keeping each servo's latest goal, so unlisted servos hold and listed ones ramp from it
        std::vector<Goal> last(servo_count_);
        for (std::size_t s = 0; s < servo_count_; ++s) {
            last[s].to = start_positions[s];
        }
        double end = 0.0;
        for (std::size_t k = 0; k < script.frames.size(); ++k) {
            const Frame& frame = script.frames[k];
            if (!(frame.duration.count() > 0.0)) {
                throw std::invalid_argument("script '" + script.name + "': frame " + std::to_string(k) +
                                            " has duration " + std::to_string(frame.duration.count()) +
                                            " s, expected > 0");
            }
            end += modifier * frame.duration.count();
            ends_.push_back(end);
            for (Goal& g : last) {
                g.from = g.to;  // a servo not listed this frame holds its previous goal
            }
            for (const Target& t : frame.targets) {
                if (t.servo >= servo_count_) {
                    throw std::invalid_argument("script '" + script.name + "': frame " + std::to_string(k) +
                                                " targets servo " + std::to_string(t.servo) + ", expected < " +
                                                std::to_string(servo_count_));
                }
                Goal& g  = last[t.servo];
                g.active = true;
                g.to     = t.position;
                g.gain   = t.gain;
                g.torque = t.torque;
            }
            std::copy(last.begin(), last.end(), goals_.begin() + static_cast<std::ptrdiff_t>(k * servo_count_));
        }
    }

    std::size_t Timeline::frame_at(double t) const {
        // the first frame whose end lies after t
        const auto it = std::upper_bound(ends_.begin(), ends_.end(), t);
        return it == ends_.end() ? (ends_.empty() ? 0 : ends_.size() - 1)
                                 : static_cast<std::size_t>(it - ends_.begin());
    }

    void Timeline::sample(double t, std::span<Setpoint> out) const {
        if (ends_.empty()) {
            std::fill(out.begin(), out.end(), Setpoint{});
            return;
        }
        t                   = std::clamp(t, 0.0, duration());
        const std::size_t k = frame_at(t);
        const double start  = k == 0 ? 0.0 : ends_[k - 1];
        const double span   = ends_[k] - start;
        const double s      = std::clamp((t - start) / span, 0.0, 1.0);
        const std::size_t n = std::min(out.size(), servo_count_);
        for (std::size_t i = 0; i < n; ++i) {
            const Goal& g = goals_[k * servo_count_ + i];
            out[i]        = Setpoint{g.active, g.from + s * (g.to - g.from), g.gain, g.torque, ends_[k], g.to};
        }
    }

}  // namespace kestrel::script
