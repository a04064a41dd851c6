// SPDX-License-Identifier: MIT
#include "kestrel/director/Priority.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace kestrel::director {
    namespace {

        // hand-built trees: groups and tasks are identified by the address of these markers
        struct Node {
            int marker = 0;
        };

        ChainLink link(const Node& group,
                       const Node& task,
                       std::uint32_t type,
                       int priority,
                       bool optional = false,
                       bool dying    = false) {
            return {&group, &task, type, priority, optional, dying};
        }

        TEST(DirectorPriority, direct_priority) {
            EXPECT_TRUE(direct_wins(1, false, 2, false));
            EXPECT_FALSE(direct_wins(2, false, 1, false));
            EXPECT_FALSE(direct_wins(1, false, 1, false)) << "a tie keeps the incumbent";
            EXPECT_FALSE(direct_wins(1, false, 100, true)) << "optional loses to non-optional";
            EXPECT_TRUE(direct_wins(100, true, 1, false));
        }

        TEST(DirectorPriority, empty_chains) {
            Node g, t;
            std::vector<ChainLink> a{link(g, t, 1, 0)};
            EXPECT_TRUE(challenger_wins({}, a));
            EXPECT_FALSE(challenger_wins(a, {}));
        }

        TEST(DirectorPriority, branch_heads_decide_at_the_common_ancestor) {
            // root A (10) -> X (0, low number) versus root B (5) -> Y (1000): A's branch wins at the root
            Node root_a, root_b, a, b, ga, gb, x, y;
            std::vector<ChainLink> chain_x{link(root_a, a, 1, 10), link(ga, x, 3, 0)};
            std::vector<ChainLink> chain_y{link(root_b, b, 2, 5), link(gb, y, 3, 1000)};
            EXPECT_FALSE(challenger_wins(chain_x, chain_y));
            EXPECT_TRUE(challenger_wins(chain_y, chain_x));
        }

        TEST(DirectorPriority, ties_keep_the_incumbent) {
            Node ra, rb, a, b;
            std::vector<ChainLink> chain_a{link(ra, a, 1, 10)};
            std::vector<ChainLink> chain_b{link(rb, b, 2, 10)};
            EXPECT_FALSE(challenger_wins(chain_a, chain_b));
            EXPECT_FALSE(challenger_wins(chain_b, chain_a));
        }

        TEST(DirectorPriority, parent_beats_child) {
            Node root, p, gp, c;
            std::vector<ChainLink> parent{link(root, p, 1, 0)};
            std::vector<ChainLink> child{link(root, p, 1, 0), link(gp, c, 2, 100)};
            EXPECT_TRUE(challenger_wins(child, parent)) << "an ancestor re-requesting its descendant's group wins";
            EXPECT_FALSE(challenger_wins(parent, child));
        }

        TEST(DirectorPriority, reemitted_branch_head_replaces_old) {
            Node root, old_task, new_task, g, sub;
            std::vector<ChainLink> incumbent{link(root, old_task, 1, 50), link(g, sub, 2, 0)};
            std::vector<ChainLink> challenger{link(root, new_task, 1, 10)};
            EXPECT_TRUE(challenger_wins(incumbent, challenger));
        }

        TEST(DirectorPriority, optional_branch_loses) {
            Node ra, rb, a, b, ga, gb, x, y;
            // a high-priority root's optional descendant loses to a low-priority root's required descendant
            std::vector<ChainLink> required{link(rb, b, 2, 1), link(gb, y, 3, 0)};
            std::vector<ChainLink> optional{link(ra, a, 1, 100), link(ga, x, 3, 0, true)};
            EXPECT_FALSE(challenger_wins(required, optional));
            EXPECT_TRUE(challenger_wins(optional, required));
            // both optional: the branch priorities decide again
            std::vector<ChainLink> optional_low{link(rb, b, 2, 1, true), link(gb, y, 3, 0)};
            EXPECT_TRUE(challenger_wins(optional_low, optional));
        }

        TEST(DirectorPriority, dying_and_zombie_branches_lose) {
            Node ra, rb, a, b, ga, gb, x, y;
            std::vector<ChainLink> dying{link(ra, a, 1, 100, false, true), link(ga, x, 3, 0)};
            std::vector<ChainLink> alive{link(rb, b, 2, 1), link(gb, y, 3, 0)};
            EXPECT_TRUE(challenger_wins(dying, alive));
            EXPECT_FALSE(challenger_wins(alive, dying));
            // a zombie link (group being torn down) has no task and loses to anyone
            std::vector<ChainLink> zombie{ChainLink{nullptr, nullptr, 1, -1000000, true, true}, link(ga, x, 3, 0)};
            EXPECT_TRUE(challenger_wins(zombie, alive));
        }

        TEST(DirectorPriority, same_requester_replaces) {
            Node root, p, g, c1, c2;
            std::vector<ChainLink> first{link(root, p, 1, 0), link(g, c1, 2, 100)};
            std::vector<ChainLink> second{link(root, p, 1, 0), link(g, c2, 2, 0)};
            EXPECT_TRUE(challenger_wins(first, second)) << "a group can always replace its own task";
        }

    }  // namespace
}  // namespace kestrel::director
