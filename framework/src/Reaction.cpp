// SPDX-License-Identifier: MIT
// Reaction, BindContext and ReactionHandle: the descriptor a reaction's words fill in through the extension
// hooks, its enable and unbind, and the handle then() returns.
#include "kestrel/framework/Reaction.hpp"

#include <algorithm>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "Lifecycle.hpp"
#include "kestrel/framework/PowerPlant.hpp"

namespace kestrel {

    using detail::LIFECYCLE_IDLE;
    using detail::LIFECYCLE_SHUTDOWN;
    using detail::LIFECYCLE_STARTUP;

    Reaction::Reaction(
        PowerPlant& plant, Reactor* reactor, std::uint64_t id, std::string label, std::string reactor_name)
        : plant_(plant), reactor_(reactor), id_(id), label_(std::move(label)), reactor_name_(std::move(reactor_name)) {}

    Reaction::~Reaction() = default;

    void Reaction::enable(bool on) {
        // only a real change reaches the hooks; the hook list is fixed once bound, so it is read without a lock
        if (enabled_.exchange(on, std::memory_order_acq_rel) == on || !bound()) {
            return;
        }
        for (auto& f : enable_hooks_) {
            f(*this, on);
        }
    }

    void Reaction::unbind() {
        if (!bound_.exchange(false, std::memory_order_acq_rel)) {
            return;
        }
        plant_.unbind(*this);
        std::vector<std::function<void(Reaction&)>> unbinders;
        {
            const std::lock_guard lock(unbind_mutex_);
            unbinders.swap(unbinders_);
        }
        for (auto& f : unbinders) {
            f(*this);
        }
    }

    void BindContext::trigger_on(TypeKey type) {
        triggers_.push_back(type);
    }
    void BindContext::every(Clock::duration period) {
        periods_.push_back(period);
    }
    void BindContext::on_startup() {
        lifecycle_.push_back(LIFECYCLE_STARTUP);
    }
    void BindContext::on_shutdown() {
        lifecycle_.push_back(LIFECYCLE_SHUTDOWN);
    }
    void BindContext::on_idle() {
        lifecycle_.push_back(LIFECYCLE_IDLE);
    }
    void BindContext::set_priority(int p) {
        reaction.priority_ = priority_set_ ? std::max(reaction.priority_, p) : p;
        priority_set_      = true;
    }
    void BindContext::set_main_thread() {
        reaction.main_thread_ = true;
    }
    void BindContext::add_group(TypeKey key, int concurrency) {
        if (concurrency < 1) {
            throw std::invalid_argument("Group: concurrency of reaction '" + reaction.label() + "' must be at least 1");
        }
        for (const auto& g : reaction.groups_) {
            if (g.first == key) {
                return;
            }
        }
        reaction.groups_.emplace_back(key, concurrency);
    }
    void BindContext::set_buffer(std::size_t n) {
        reaction.buffer_ = std::min(reaction.buffer_, n);
    }

    void BindContext::commit() {
        const std::shared_ptr<Reaction> self = reaction.shared_from_this();
        for (TypeKey type : triggers_) {
            if (std::find(reaction.triggers_.begin(), reaction.triggers_.end(), type) == reaction.triggers_.end()) {
                reaction.triggers_.push_back(type);
                plant.bind_trigger(self, type);
            }
        }
        for (auto period : periods_) {
            plant.bind_every(self, period);
        }
        for (int which : lifecycle_) {
            plant.bind_lifecycle(self, which);
        }
        for (auto& f : after_) {
            f(reaction);
        }
    }

    void ReactionHandle::enable(bool on) const {
        if (auto r = reaction_.lock()) {
            r->enable(on);
        }
    }
    bool ReactionHandle::enabled() const {
        auto r = reaction_.lock();
        return r && r->enabled();
    }
    void ReactionHandle::unbind() const {
        if (auto r = reaction_.lock()) {
            r->unbind();
        }
    }
    ReactionHandle::operator bool() const {
        auto r = reaction_.lock();
        return r && r->bound();
    }

}  // namespace kestrel
