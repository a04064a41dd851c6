// SPDX-License-Identifier: MIT
#include "kestrel/director/Priority.hpp"

#include <algorithm>

namespace kestrel::director {

    bool direct_wins(int incumbent_priority,
                     bool incumbent_optional,
                     int challenger_priority,
                     bool challenger_optional) {
        // optional always loses to non-optional
        if (incumbent_optional != challenger_optional) {
            return incumbent_optional;
        }
        // strictly greater needed: ties keep the incumbent
        return challenger_priority > incumbent_priority;
    }

    bool challenger_wins(std::span<const ChainLink> incumbent, std::span<const ChainLink> challenger) {
        // nothing to take over, or nothing taking over
        if (incumbent.empty()) {
            return true;
        }
        if (challenger.empty()) {
            return false;
        }
        // a group can always replace its own task
        if (incumbent.back().group == challenger.back().group) {
            return true;
        }

        // strip the common ancestors from the top
        std::size_t k = 0;
        while (k < incumbent.size() && k < challenger.size() && incumbent[k].task != nullptr &&
               incumbent[k].task == challenger[k].task) {
            ++k;
        }
        // the challenger is an ancestor of the incumbent: parent beats child
        if (k == challenger.size()) {
            return true;
        }
        if (k == incumbent.size()) {
            return false;
        }

        const ChainLink& head_i = incumbent[k];
        const ChainLink& head_c = challenger[k];
        // a new instance of the same branch head (re-emitted task) replaces the old one
        if (head_i.group == head_c.group && head_i.type == head_c.type) {
            return true;
        }
        // anyone beats a dying branch
        if (head_i.dying != head_c.dying) {
            return head_i.dying;
        }
        // optional-ness is that of the whole branch below the common ancestor
        auto optional_below = [k](std::span<const ChainLink> chain) {
            return std::any_of(chain.begin() + static_cast<std::ptrdiff_t>(k), chain.end(), [](const ChainLink& l) {
                return l.optional;
            });
        };
        const bool opt_i = optional_below(incumbent);
        const bool opt_c = optional_below(challenger);
        if (opt_i != opt_c) {
            return opt_i;
        }
        return head_c.priority > head_i.priority;
    }

}  // namespace kestrel::director
