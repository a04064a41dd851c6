// SPDX-License-Identifier: MIT
#include "kestrel/director/Solver.hpp"

#include <algorithm>
#include <climits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "kestrel/director/Priority.hpp"

namespace kestrel::director {

    std::string_view to_string(RunReason reason) {
        switch (reason) {
            case RunReason::OTHER_TRIGGER:
                return "OTHER_TRIGGER";
            case RunReason::NEW_TASK:
                return "NEW_TASK";
            case RunReason::STARTED:
                return "STARTED";
            case RunReason::STOPPED:
                return "STOPPED";
            case RunReason::SUBTASK_DONE:
                return "SUBTASK_DONE";
            case RunReason::PUSHED:
                return "PUSHED";
            case RunReason::WAIT:
                return "WAIT";
        }
        return "UNKNOWN";
    }

    std::string_view to_string(RunState state) {
        switch (state) {
            case RunState::NO_TASK:
                return "NO_TASK";
            case RunState::QUEUED:
                return "QUEUED";
            case RunState::RUNNING:
                return "RUNNING";
        }
        return "UNKNOWN";
    }

    namespace {

        struct Group;

        struct Provider {
            struct When {
                TypeId state;
                std::function<bool(int)> validator;
                std::string text;
                bool current = false;
            };
            ProviderId id     = NO_PROVIDER;
            ProviderKind kind = ProviderKind::PROVIDE;
            Group* group      = nullptr;
            std::string name;
            std::vector<When> whens;
            std::vector<CausingSpec> causing;
            std::vector<TypeId> needs;
            bool enabled    = true;
            bool removed    = false;
            int pushed_runs = 0;
        };

        struct Task {
            TaskId id        = 0;
            TypeId type      = 0;
            Group* requester = nullptr;
            std::shared_ptr<const void> data;
            int priority  = 0;
            bool optional = false;
            std::string name;
            bool dying = false;
            bool dead  = false;
            std::vector<Group*> watching;  // groups whose watcher lists hold this task
            std::vector<Group*> uses;      // groups held through Needs when it last ran
        };
        using TaskPtr = std::shared_ptr<Task>;

        struct Group {
            TypeId type         = 0;
            bool is_root        = false;
            std::uint64_t order = 0;
            std::vector<Provider*> providers;  // PROVIDE, declaration order
            std::vector<Provider*> starts;
            std::vector<Provider*> stops;
            TaskPtr active_task;
            Provider* active_provider = nullptr;
            std::vector<TaskPtr> subtasks;  // current pack (sorted)
            std::vector<TaskPtr> watchers;
            bool done = false;
            std::optional<std::string> failure;  // with done: the task could not be done, and why
            bool zombie = false;
            TaskPtr pushing_task;
            Provider* pushed_provider = nullptr;
            std::optional<WaitId> wait;
            bool warned_missing = false;
        };

        enum Level { RUNNABLE = 0, PUSHABLE = 1, BLOCKED = 2 };

        struct PushPlan {
            Group* group;
            Provider* provider;
            int depth;
        };

        struct Solution {
            Level level        = BLOCKED;
            Provider* provider = nullptr;
            std::vector<Group*> used;
            std::vector<Group*> watch;
            std::vector<PushPlan> pushes;
        };

        template <typename T>
        void add_unique(std::vector<T>& v, const T& x) {
            if (std::find(v.begin(), v.end(), x) == v.end()) {
                v.push_back(x);
            }
        }

        template <typename T>
        void add_all(std::vector<T>& v, const std::vector<T>& xs) {
            for (const auto& x : xs) {
                add_unique(v, x);
            }
        }

        template <typename T>
        bool contains(const std::vector<T>& v, const T& x) {
            return std::find(v.begin(), v.end(), x) != v.end();
        }

        // merges push plans per group: deeper prerequisites win, equal depths must agree
        bool merge_pushes(std::vector<PushPlan>& into, const std::vector<PushPlan>& from) {
            for (const auto& p : from) {
                auto it = std::find_if(into.begin(), into.end(), [&](const PushPlan& q) { return q.group == p.group; });
                if (it == into.end()) {
                    into.push_back(p);
                } else if (it->provider == p.provider) {
                    it->depth = std::max(it->depth, p.depth);
                } else if (p.depth > it->depth) {
                    *it = p;
                } else if (p.depth == it->depth) {
                    return false;
                }
            }
            return true;
        }

    }  // namespace

    struct Solver::Impl {
        Host& host;
        Timer& timer;
        SolverConfig config;

        std::vector<std::string> type_names;
        std::unordered_map<std::string, TypeId> type_ids;
        std::vector<std::unique_ptr<Provider>> providers;  // index = id - 1
        std::map<TypeId, std::unique_ptr<Group>> groups;
        std::map<TypeId, std::unique_ptr<Group>> roots;
        std::map<TypeId, int> states;
        std::uint64_t next_group_order = 0;
        TaskId next_task_id            = 1;
        WaitId next_wait_id            = 1;
        std::uint64_t changes          = 0;
        int depth                      = 0;
        bool depth_reported            = false;
        // packs being solved (innermost last) and packs to solve again when their solve ends
        std::vector<Group*> solving;
        std::vector<Group*> dirty;
        // the task on whose behalf the current evaluation may push (ladders evaluate with other authorities)
        const Task* push_origin = nullptr;

        Impl(Host& h, Timer& t, SolverConfig c) : host(h), timer(t), config(c) {}

        // ---- lookup -------------------------------------------------------------------------------------------------

        const std::string& name_of(TypeId t) const {
            static const std::string unknown = "<unknown>";
            return t < type_names.size() ? type_names[t] : unknown;
        }

        Group* group_of(TypeId type) {
            auto& g = groups[type];
            if (!g) {
                g        = std::make_unique<Group>();
                g->type  = type;
                g->order = next_group_order++;
            }
            return g.get();
        }

        Group* root_of(TypeId type) {
            auto& g = roots[type];
            if (!g) {
                g          = std::make_unique<Group>();
                g->type    = type;
                g->is_root = true;
                g->order   = next_group_order++;
            }
            return g.get();
        }

        Provider* provider_of(ProviderId id) const {
            if (id == NO_PROVIDER || id > providers.size()) {
                return nullptr;
            }
            Provider* p = providers[id - 1].get();
            return p->removed ? nullptr : p;
        }

        std::string describe(const Task& t) const {
            std::ostringstream os;
            os << name_of(t.type) << "#" << t.id;
            if (!t.name.empty()) {
                os << " '" << t.name << "'";
            }
            return os.str();
        }

        // ---- priority -----------------------------------------------------------------------------------------------

        // ancestor chain from the root down to t; a zombie or broken link is given the lowest standing
        std::vector<ChainLink> chain(const Task& t) const {
            std::vector<ChainLink> out;
            const Task* cur = &t;
            int guard       = 0;
            while (cur != nullptr && guard++ < 1000) {
                out.push_back({cur->requester, cur, cur->type, cur->priority, cur->optional, cur->dying || cur->dead});
                const Group* req = cur->requester;
                if (req == nullptr || req->is_root) {
                    break;
                }
                if (req->zombie || !req->active_task) {
                    out.push_back({nullptr, nullptr, req->type, INT_MIN, true, true});
                    break;
                }
                cur = req->active_task.get();
            }
            std::reverse(out.begin(), out.end());
            return out;
        }

        bool challenge(const Task* incumbent, const Task* challenger) const {
            if (incumbent == nullptr) {
                return true;
            }
            if (challenger == nullptr) {
                return false;
            }
            if (incumbent == challenger) {
                return true;
            }
            auto ci = chain(*incumbent);
            auto cc = chain(*challenger);
            return challenger_wins(ci, cc);
        }

        // whether a is t or one of t's ancestors
        bool is_ancestor(const Task* a, const Task* t) const {
            int guard = 0;
            while (t != nullptr && guard++ < 1000) {
                if (t == a) {
                    return true;
                }
                const Group* req = t->requester;
                if (req == nullptr || req->is_root) {
                    return false;
                }
                t = req->active_task.get();
            }
            return false;
        }

        // orders tasks best first by challenge priority (insertion keeps emission order among equals)
        std::vector<TaskPtr> sorted_best_first(const std::vector<TaskPtr>& tasks) const {
            std::vector<TaskPtr> out;
            for (const auto& t : tasks) {
                auto it = out.begin();
                while (it != out.end() && !challenge(it->get(), t.get())) {
                    ++it;
                }
                out.insert(it, t);
            }
            return out;
        }

        // ---- watching -----------------------------------------------------------------------------------------------

        void unwatch(Task& t) {
            for (Group* g : t.watching) {
                auto& w = g->watchers;
                w.erase(std::remove_if(w.begin(), w.end(), [&](const TaskPtr& x) { return x.get() == &t; }), w.end());
            }
            t.watching.clear();
        }

        void watch(const TaskPtr& t, Group* g) {
            if (!contains(t->watching, g)) {
                t->watching.push_back(g);
                g->watchers.push_back(t);
            }
        }

        // ---- evaluation ---------------------------------------------------------------------------------------------

        Solution evaluate_group(Group* g,
                                const Task& authority,
                                std::vector<Provider*>& visited,
                                const std::vector<Group*>& used) {
            Solution out;
            add_unique(out.watch, g);
            if (g->providers.empty()) {
                if (!g->warned_missing) {
                    g->warned_missing = true;
                    host.log(LogLevel::WARN,
                             "director: no provider for task type " + name_of(g->type) + " (requested by " +
                                 describe(authority) + "); the task waits until one is added");
                }
                return out;
            }
            // a pushed group only offers the pushed provider to tasks that cannot outrank the pusher
            const bool restricted = g->pushing_task && g->pushed_provider != nullptr &&
                                    g->pushing_task.get() != &authority &&
                                    !challenge(g->pushing_task.get(), &authority);
            bool have_push = false;
            Solution push;
            for (Provider* p : g->providers) {
                if (!p->enabled || (restricted && p != g->pushed_provider)) {
                    continue;
                }
                Solution s = evaluate_provider(p, authority, visited, used);
                add_all(out.watch, s.watch);
                if (s.level == RUNNABLE) {
                    s.watch = out.watch;
                    return s;
                }
                if (s.level == PUSHABLE && !have_push) {
                    have_push = true;
                    push      = std::move(s);
                }
            }
            if (have_push) {
                push.watch = out.watch;
                return push;
            }
            return out;
        }

        Solution evaluate_provider(Provider* p,
                                   const Task& authority,
                                   std::vector<Provider*>& visited,
                                   const std::vector<Group*>& used) {
            Solution s;
            s.provider = p;
            Group* g   = p->group;
            add_unique(s.watch, g);
            // loop guard per provider, so ladders inside one group still work
            if (contains(visited, p)) {
                return s;
            }
            // the task must outrank whoever holds the group now
            if (g->active_task && g->active_task.get() != &authority && !challenge(g->active_task.get(), &authority)) {
                return s;
            }
            // two siblings of one pack cannot both hold one group
            if (contains(used, g)) {
                return s;
            }
            // running tasks reserve the groups they Need: only a task that outranks them may take one
            for (const auto& w : g->watchers) {
                if (w.get() == &authority || w->dead || !contains(w->uses, g) || group_of(w->type)->active_task != w ||
                    is_ancestor(w.get(), &authority)) {
                    continue;
                }
                if (!challenge(w.get(), &authority)) {
                    return s;
                }
            }
            visited.push_back(p);
            struct Pop {
                std::vector<Provider*>& v;
                ~Pop() { v.pop_back(); }
            } pop{visited};

            Level level = RUNNABLE;
            // unmet Whens need something that can cause them; the pushed provider itself is exempt
            const bool pushed_target = g->pushing_task && g->pushed_provider == p;
            for (const auto& when : p->whens) {
                if (when.current || pushed_target) {
                    continue;
                }
                Solution c = evaluate_causing(when, authority, visited);
                add_all(s.watch, c.watch);
                if (c.level == BLOCKED || !merge_pushes(s.pushes, c.pushes)) {
                    s.level = BLOCKED;
                    return s;
                }
                level = PUSHABLE;
            }
            // every Needs group must be winnable by the same authority
            std::vector<Group*> local_used = used;
            local_used.push_back(g);
            s.used.push_back(g);
            for (TypeId need : p->needs) {
                Solution n = evaluate_group(group_of(need), authority, visited, local_used);
                add_all(s.watch, n.watch);
                if (n.level == BLOCKED || !merge_pushes(s.pushes, n.pushes)) {
                    s.level = BLOCKED;
                    return s;
                }
                level = std::max(level, n.level);
                add_all(s.used, n.used);
                add_all(local_used, n.used);
            }
            s.level = level;
            return s;
        }

        Solution evaluate_causing(const Provider::When& when, const Task& authority, std::vector<Provider*>& visited) {
            const Task& pusher = push_origin != nullptr ? *push_origin : authority;
            Solution out;
            int best_depth = INT_MAX;
            std::vector<PushPlan> best;
            std::vector<Group*> ordered;
            for (auto& [type, g] : groups) {
                if (g->active_task) {
                    ordered.push_back(g.get());
                }
            }
            std::sort(
                ordered.begin(), ordered.end(), [](const Group* a, const Group* b) { return a->order < b->order; });
            // only groups that are running can be pushed: pushing never starts a group nobody asked for
            for (Group* h : ordered) {
                for (Provider* q : h->providers) {
                    if (!q->enabled) {
                        continue;
                    }
                    const bool causes = std::any_of(q->causing.begin(), q->causing.end(), [&](const CausingSpec& c) {
                        return c.state == when.state && when.validator(c.value);
                    });
                    if (!causes) {
                        continue;
                    }
                    add_unique(out.watch, h);
                    // the pusher must outrank the group's own task and any pusher already there
                    if (!h->active_task || !challenge(h->active_task.get(), &pusher)) {
                        continue;
                    }
                    if (h->pushing_task && h->pushing_task.get() != &pusher &&
                        !challenge(h->pushing_task.get(), &pusher)) {
                        continue;
                    }
                    TaskPtr own = h->active_task;
                    Solution qs = evaluate_provider(q, *own, visited, {});
                    add_all(out.watch, qs.watch);
                    int depth = 0;
                    std::vector<PushPlan> plans;
                    if (qs.level == RUNNABLE) {
                        plans.push_back({h, q, 0});
                    } else if (qs.level == PUSHABLE) {
                        // a ladder: push the candidate's prerequisites first
                        for (auto plan : qs.pushes) {
                            plan.depth += 1;
                            depth = std::max(depth, plan.depth);
                            plans.push_back(plan);
                        }
                    } else {
                        continue;
                    }
                    if (depth < best_depth) {
                        best_depth = depth;
                        best       = std::move(plans);
                    } else if (depth == best_depth) {
                        std::vector<PushPlan> merged = best;
                        if (merge_pushes(merged, plans)) {
                            best = std::move(merged);
                        }
                    }
                }
            }
            if (!best.empty()) {
                out.level  = PUSHABLE;
                out.pushes = std::move(best);
            }
            return out;
        }

        // ---- execution ----------------------------------------------------------------------------------------------

        struct DepthGuard {
            Impl& s;
            bool ok;
            explicit DepthGuard(Impl& impl) : s(impl), ok(++impl.depth <= impl.config.max_depth) {
                if (!ok && !s.depth_reported) {
                    s.depth_reported = true;
                    s.host.log(LogLevel::ERROR,
                               "director: re-evaluation nested deeper than " + std::to_string(s.config.max_depth) +
                                   " levels (a cycle between providers?); cut off");
                }
            }
            ~DepthGuard() {
                if (--s.depth == 0) {
                    s.depth_reported = false;
                }
            }
        };

        void run_on_provider(const TaskPtr& t, Provider* p, RunReason reason) {
            Group* x       = p->group;
            bool starting  = x->active_provider == nullptr;
            x->active_task = t;
            x->zombie      = false;
            ++changes;
            // a group gaining control runs its Start providers before the first Provide run
            if (starting) {
                for (Provider* s : x->starts) {
                    host.run_inline({s->id, RunReason::STARTED, t->id, t->data});
                }
            }
            if (x->active_provider != p) {
                p->pushed_runs = 0;
            }
            x->active_provider = p;
            host.submit({p->id, reason, t->id, t->data});
        }

        // solve the current pack of a group again (the group's provider is not re-run)
        void solve_pack(Group* g) {
            // a pack re-solved from inside its own solve (a pack competing with itself through Needs or
            // descendants) is re-solved after it instead, a bounded number of times, so nothing recurses forever
            if (contains(solving, g)) {
                add_unique(dirty, g);
                return;
            }
            solving.push_back(g);
            solve_pack_once(g);
            for (int pass = 1; contains(dirty, g); ++pass) {
                dirty.erase(std::remove(dirty.begin(), dirty.end(), g), dirty.end());
                if (pass > config.max_resolves) {
                    host.log(LogLevel::WARN,
                             "director: the pack of " + name_of(g->type) +
                                 " keeps changing while it is solved (its tasks compete with each " +
                                 "other's subtasks); left as it is after " + std::to_string(config.max_resolves) +
                                 " passes");
                    break;
                }
                solve_pack_once(g);
            }
            solving.erase(std::find(solving.begin(), solving.end(), g));
        }

        // whether x is held by a descendant of another task of the same pack
        bool held_inside(const Group* x, const std::vector<TaskPtr>& pack, const TaskPtr& t) const {
            if (!x->active_task || x->active_task == t) {
                return false;
            }
            return std::any_of(pack.begin(), pack.end(), [&](const TaskPtr& sib) {
                return sib != t && !sib->dead && is_ancestor(sib.get(), x->active_task.get());
            });
        }

        void solve_pack_once(Group* g) {
            DepthGuard guard(*this);
            if (!guard.ok) {
                return;
            }

            if (!g->is_root && !g->active_task) {
                return;
            }
            std::vector<TaskPtr> pack;
            for (auto& t : g->subtasks) {
                if (!t->dead && !t->dying) {
                    pack.push_back(t);
                }
            }
            for (auto& t : pack) {
                unwatch(*t);
            }

            // the non-optional part runs as a unit: all or nothing
            std::vector<Group*> used;
            std::vector<std::pair<TaskPtr, Solution>> prefix;
            std::vector<std::pair<TaskPtr, Solution>> internal;
            Level level = RUNNABLE;
            for (auto& t : pack) {
                if (t->optional) {
                    continue;
                }
                std::vector<Provider*> visited;
                push_origin = t.get();
                Solution s  = evaluate_group(group_of(t->type), *t, visited, used);
                push_origin = nullptr;
                // a task blocked by a group that a sibling's own descendant holds waits without failing the pack:
                // the pack already holds that group (otherwise the pack would stop and restart itself forever)
                if (s.level == BLOCKED && std::any_of(s.watch.begin(), s.watch.end(), [&](const Group* w) {
                        return held_inside(w, pack, t);
                    })) {
                    internal.emplace_back(t, std::move(s));
                    continue;
                }
                add_all(used, s.used);
                level = std::max(level, s.level);
                prefix.emplace_back(t, std::move(s));
            }
            execute(prefix, level);
            execute(internal, BLOCKED);

            // optional tasks run one by one, never better than the non-optional part did
            for (auto& t : pack) {
                if (!t->optional || t->dead) {
                    continue;
                }
                std::vector<Provider*> visited;
                push_origin = t.get();
                Solution s  = evaluate_group(group_of(t->type), *t, visited, used);
                push_origin = nullptr;
                Level l     = std::max(level, s.level);
                if (l == RUNNABLE) {
                    add_all(used, s.used);
                }
                std::vector<std::pair<TaskPtr, Solution>> one;
                one.emplace_back(t, std::move(s));
                execute(one, l);
            }
        }

        void execute(std::vector<std::pair<TaskPtr, Solution>>& items, Level level) {
            for (auto& [t, s] : items) {
                if (t->dead) {
                    continue;
                }
                for (Group* w : s.watch) {
                    watch(t, w);
                }
                for (Group* u : s.used) {
                    watch(t, u);
                }
            }
            if (level == RUNNABLE) {
                std::vector<TaskPtr> displaced;
                std::vector<Group*> changed;
                for (auto& [t, s] : items) {
                    if (t->dead) {
                        continue;
                    }
                    Group* x = s.provider->group;
                    t->uses.clear();
                    for (Group* u : s.used) {
                        if (u != x) {
                            t->uses.push_back(u);
                        }
                    }
                    if (x->active_task == t && x->active_provider == s.provider) {
                        continue;
                    }
                    RunReason reason = RunReason::NEW_TASK;
                    if (x->active_task == t) {
                        reason = (x->pushing_task && x->pushed_provider == s.provider) ? RunReason::PUSHED
                                                                                       : RunReason::NEW_TASK;
                    } else if (x->active_task && x->active_task->requester != t->requester) {
                        displaced.push_back(x->active_task);
                    }
                    run_on_provider(t, s.provider, reason);
                    changed.push_back(x);
                }
                // running tasks that relied on a group through Needs re-solve when it changed hands
                std::vector<TaskPtr> users;
                for (Group* x : changed) {
                    for (auto& w : x->watchers) {
                        if (w->dead || !contains(w->uses, x) || x->active_task == w) {
                            continue;
                        }
                        Group* wg = group_of(w->type);
                        if (wg->active_task == w && !challenge(x->active_task.get(), w.get())) {
                            add_unique(users, w);
                        }
                    }
                }
                for (auto& w : sorted_best_first(users)) {
                    if (!w->dead && w->requester != nullptr) {
                        solve_pack(w->requester);
                    }
                }
                // displaced tasks' requesters find another way or start watching, best first
                for (auto& d : sorted_best_first(displaced)) {
                    if (!d->dead && d->requester != nullptr) {
                        solve_pack(d->requester);
                    }
                }
                return;
            }
            if (level == PUSHABLE) {
                for (auto& [t, s] : items) {
                    if (t->dead) {
                        continue;
                    }
                    for (const auto& plan : s.pushes) {
                        Group* y = plan.group;
                        if (y->pushing_task == t && y->pushed_provider == plan.provider) {
                            continue;
                        }
                        if (!y->active_task) {
                            continue;
                        }
                        if (y->pushing_task && y->pushing_task != t && !challenge(y->pushing_task.get(), t.get())) {
                            continue;
                        }
                        y->pushing_task    = t;
                        y->pushed_provider = plan.provider;
                        ++changes;
                        // the pushed group's own task is redirected to the causing provider
                        solve_pack(y->active_task->requester);
                    }
                }
            }
            // a pack that cannot run as a whole gives up what it held, keeping its pushes while it waits
            for (auto& [t, s] : items) {
                if (!t->dead) {
                    unassign(t);
                }
            }
        }

        // take a task off its group; a watcher may take the group over seamlessly, else the group stops
        void unassign(const TaskPtr& t) {
            Group* x = group_of(t->type);
            if (x->active_task != t) {
                return;
            }
            ++changes;
            x->active_task = nullptr;
            x->done        = false;
            x->failure.reset();
            x->zombie = true;
            reevaluate_group(x);
            if (x->active_task) {
                x->zombie = false;
                return;
            }
            // a nested hand-over and removal may already have stopped the group
            if (x->active_provider == nullptr) {
                x->zombie = false;
                return;
            }
            for (Provider* s : x->stops) {
                host.run_inline({s->id, RunReason::STOPPED, t->id, t->data});
            }
            x->active_provider = nullptr;
            if (x->wait) {
                timer.cancel(*x->wait);
                x->wait.reset();
            }
            auto subtasks = std::move(x->subtasks);
            x->subtasks.clear();
            for (auto& st : subtasks) {
                destroy(st);
            }
            x->zombie = false;
            // a push cannot work without a running group, so it is released
            if (x->pushing_task) {
                TaskPtr pusher = std::move(x->pushing_task);
                x->pushing_task.reset();
                x->pushed_provider = nullptr;
                if (!pusher->dead && pusher->requester != nullptr) {
                    solve_pack(pusher->requester);
                }
            }
        }

        // a task leaves its pack for good
        void destroy(const TaskPtr& t) {
            if (t->dead) {
                return;
            }
            t->dead = true;
            ++changes;
            unwatch(*t);
            unassign(t);
            // pushes it held are released and the pushed groups return to their preferred providers
            std::vector<Group*> released;
            for (auto& [type, y] : groups) {
                if (y->pushing_task == t) {
                    y->pushing_task.reset();
                    y->pushed_provider = nullptr;
                    released.push_back(y.get());
                }
            }
            for (Group* y : released) {
                reevaluate_group(y);
            }
        }

        // retry engine: something about this group changed
        void reevaluate_group(Group* x) {
            DepthGuard guard(*this);
            if (!guard.ok) {
                return;
            }
            if (x->is_root) {
                solve_pack(x);
                return;
            }
            TaskPtr original = x->active_task;
            std::vector<TaskPtr> live;
            for (auto& w : x->watchers) {
                if (!w->dead && w != x->active_task) {
                    live.push_back(w);
                }
            }
            for (auto& w : sorted_best_first(live)) {
                if (w->dead || w == x->active_task) {
                    continue;
                }
                if (x->active_task && !challenge(x->active_task.get(), w.get())) {
                    continue;
                }
                if (w->requester != nullptr) {
                    solve_pack(w->requester);
                }
                if (x->active_task == w) {
                    break;
                }
            }
            // the group's own task may now prefer another provider, or be blocked
            if (x->active_task && x->active_task == original && original->requester != nullptr) {
                solve_pack(original->requester);
            }
        }

        void reevaluate_children(Group* x) {
            TaskPtr before = x->active_task;
            reevaluate_group(x);
            if (before && x->active_task == before) {
                auto subtasks = x->subtasks;
                for (auto& st : subtasks) {
                    Group* y = group_of(st->type);
                    if (!st->dead && y->active_task == st) {
                        reevaluate_children(y);
                    }
                }
            }
        }

        // a group's provider emitted a new pack (or a root task changed)
        void replace_pack(Group* g, std::vector<TaskSpec> specs, ProviderId from) {
            std::vector<TaskPtr> fresh;
            for (auto& spec : specs) {
                if (!spec.data) {
                    continue;
                }
                if (std::any_of(fresh.begin(), fresh.end(), [&](const TaskPtr& t) { return t->type == spec.type; })) {
                    host.log(LogLevel::ERROR,
                             "director: provider " + provider_name(from) + " emitted two tasks of type " +
                                 name_of(spec.type) + " in one pack; only the first is kept");
                    continue;
                }
                auto t       = std::make_shared<Task>();
                t->id        = next_task_id++;
                t->type      = spec.type;
                t->requester = g;
                t->data      = std::move(spec.data);
                t->priority  = spec.priority;
                t->optional  = spec.optional;
                t->name      = std::move(spec.name);
                fresh.push_back(std::move(t));
            }
            // non-optional first, then higher priority first, emission order otherwise
            std::stable_sort(fresh.begin(), fresh.end(), [](const TaskPtr& a, const TaskPtr& b) {
                if (a->optional != b->optional) {
                    return !a->optional;
                }
                return a->priority > b->priority;
            });

            std::vector<TaskPtr> old = g->subtasks;
            std::vector<TaskPtr> replaced;
            for (auto& n : fresh) {
                auto it = std::find_if(old.begin(), old.end(), [&](const TaskPtr& o) { return o->type == n->type; });
                if (it == old.end()) {
                    continue;
                }
                TaskPtr o = *it;
                replaced.push_back(o);
                // pushes follow the task to its new instance
                for (auto& [type, y] : groups) {
                    if (y->pushing_task == o) {
                        y->pushing_task = n;
                    }
                }
                // a lowered priority takes effect at once so that a competitor can win what the old one held
                if (direct_wins(n->priority, n->optional, o->priority, o->optional)) {
                    o->priority = n->priority;
                    o->optional = n->optional;
                    Group* y    = group_of(o->type);
                    if (y->active_task == o) {
                        reevaluate_children(y);
                    }
                }
            }
            // tasks not re-emitted die at the end, so nothing sneaks into what they held in between
            std::vector<TaskPtr> dying;
            for (auto& o : old) {
                if (!contains(replaced, o) && !o->dead) {
                    o->dying = true;
                    dying.push_back(o);
                }
            }
            // the pack may have been torn down while lowering priorities
            if (!g->is_root && !g->active_task) {
                for (auto& n : fresh) {
                    n->dead = true;
                }
                return;
            }
            std::vector<TaskPtr> keep_dying;
            g->subtasks = fresh;
            for (auto& d : dying) {
                g->subtasks.push_back(d);
            }
            ++changes;
            solve_pack(g);
            // the replaced instances and the dying tasks go
            for (auto& o : replaced) {
                destroy(o);
            }
            for (auto& d : dying) {
                destroy(d);
            }
            auto& st = g->subtasks;
            st.erase(std::remove_if(st.begin(), st.end(), [](const TaskPtr& t) { return t->dead; }), st.end());
        }

        std::string provider_name(ProviderId id) const {
            if (id == NO_PROVIDER) {
                return "<root>";
            }
            if (id > providers.size()) {
                return "#" + std::to_string(id);
            }
            return providers[id - 1]->name;
        }

        void accept_pack(Provider* p, Pack pack) {
            Group* g = p->group;
            if (pack.keep) {
                if (!pack.tasks.empty() || pack.done) {
                    host.log(LogLevel::WARN,
                             "director: provider " + p->name +
                                 " emitted Continue together with other tasks; they are " + "ignored");
                }
                return;
            }
            if (pack.done) {
                if (!pack.tasks.empty()) {
                    host.log(LogLevel::WARN,
                             "director: provider " + p->name + " emitted Done together with other tasks; they are " +
                                 "ignored");
                }
                if (g->done && g->failure == pack.failure) {
                    return;
                }
                g->done    = true;
                g->failure = pack.failure;
                ++changes;
                if (pack.failure) {
                    host.log(LogLevel::WARN, "director: provider " + p->name + " failed its task: " + *pack.failure);
                }
                Group* parent = g->active_task->requester;
                if (parent->is_root) {
                    // Done on a root task removes it
                    replace_pack(parent, {}, NO_PROVIDER);
                } else if (parent->active_provider != nullptr && parent->active_task) {
                    host.submit({parent->active_provider->id,
                                 RunReason::SUBTASK_DONE,
                                 parent->active_task->id,
                                 parent->active_task->data});
                }
                return;
            }
            g->done = false;
            g->failure.reset();
            // a Wait belongs to the pack: re-emitting without it cancels it
            if (g->wait) {
                timer.cancel(*g->wait);
                g->wait.reset();
            }
            if (pack.wait) {
                g->wait = next_wait_id++;
                timer.schedule(*g->wait, *pack.wait);
            }
            // a pushed provider that keeps running without reaching its state is reported once
            if (g->pushing_task && g->pushed_provider == p) {
                if (++p->pushed_runs == config.push_warning_runs) {
                    host.log(LogLevel::WARN,
                             "director: provider " + p->name + " has run " + std::to_string(p->pushed_runs) +
                                 " times for a push by " + describe(*g->pushing_task) +
                                 " without reaching its Causing state");
                }
            }
            replace_pack(g, std::move(pack.tasks), p->id);
        }

        void reevaluate_for_provider_change(Group* x) {
            // watchers may now be runnable; the group's own task may prefer or lose a provider
            if (x->active_task && x->active_provider != nullptr &&
                (x->active_provider->removed || !x->active_provider->enabled)) {
                TaskPtr own = x->active_task;
                solve_pack(own->requester);
                if (x->active_task == own && (x->active_provider->removed || !x->active_provider->enabled)) {
                    // nothing else can run it: it has to stop
                    host.log(LogLevel::ERROR,
                             "director: the active provider of " + name_of(x->type) +
                                 " went away and no other provider " + "can run " + describe(*own));
                    unassign(own);
                }
            }
            reevaluate_group(x);
        }
    };

    // ---- public API
    // -----------------------------------------------------------------------------------------------------

    Solver::Solver(Host& host, Timer& timer, SolverConfig config) : impl(std::make_unique<Impl>(host, timer, config)) {}
    Solver::~Solver() = default;

    TypeId Solver::register_type(const std::string& name) {
        auto it = impl->type_ids.find(name);
        if (it != impl->type_ids.end()) {
            return it->second;
        }
        auto id = static_cast<TypeId>(impl->type_names.size());
        impl->type_names.push_back(name);
        impl->type_ids.emplace(name, id);
        return id;
    }

    const std::string& Solver::type_name(TypeId type) const {
        return impl->name_of(type);
    }

    ProviderId Solver::add_provider(ProviderSpec spec) {
        auto& s = *impl;
        if (spec.type >= s.type_names.size()) {
            throw std::invalid_argument("director: provider '" + spec.name + "' provides an unregistered type id " +
                                        std::to_string(spec.type));
        }
        if (spec.kind != ProviderKind::PROVIDE &&
            (!spec.whens.empty() || !spec.causing.empty() || !spec.needs.empty())) {
            throw std::invalid_argument(
                "director: " + std::string(spec.kind == ProviderKind::START ? "Start" : "Stop") + " provider '" +
                spec.name + "' for " + s.name_of(spec.type) + " may not use When, Causing or Needs");
        }
        for (const auto& w : spec.whens) {
            if (!w.validator) {
                throw std::invalid_argument("director: provider '" + spec.name + "' has a When without a comparison");
            }
        }
        auto p     = std::make_unique<Provider>();
        p->id      = static_cast<ProviderId>(s.providers.size() + 1);
        p->kind    = spec.kind;
        p->name    = spec.name.empty() ? s.name_of(spec.type) + " provider #" + std::to_string(p->id) : spec.name;
        p->group   = s.group_of(spec.type);
        p->causing = std::move(spec.causing);
        p->needs   = std::move(spec.needs);
        for (auto& w : spec.whens) {
            auto state   = s.states.find(w.state);
            bool current = state != s.states.end() && w.validator(state->second);
            p->whens.push_back({w.state, std::move(w.validator), std::move(w.text), current});
        }
        Provider* raw = p.get();
        s.providers.push_back(std::move(p));
        switch (raw->kind) {
            case ProviderKind::PROVIDE:
                raw->group->providers.push_back(raw);
                break;
            case ProviderKind::START:
                raw->group->starts.push_back(raw);
                break;
            case ProviderKind::STOP:
                raw->group->stops.push_back(raw);
                break;
        }
        ++s.changes;
        // tasks waiting for a provider of this type may run now
        if (raw->kind == ProviderKind::PROVIDE) {
            raw->group->warned_missing = false;
            s.reevaluate_group(raw->group);
        }
        return raw->id;
    }

    void Solver::remove_provider(ProviderId id) {
        auto& s     = *impl;
        Provider* p = s.provider_of(id);
        if (p == nullptr) {
            return;
        }
        p->removed = true;
        p->enabled = false;
        Group* g   = p->group;
        auto erase = [p](std::vector<Provider*>& v) { v.erase(std::remove(v.begin(), v.end(), p), v.end()); };
        erase(g->providers);
        erase(g->starts);
        erase(g->stops);
        for (auto& [type, y] : s.groups) {
            if (y->pushed_provider == p) {
                y->pushed_provider = nullptr;
                y->pushing_task.reset();
            }
        }
        ++s.changes;
        s.reevaluate_for_provider_change(g);
    }

    void Solver::set_enabled(ProviderId id, bool enabled) {
        auto& s     = *impl;
        Provider* p = s.provider_of(id);
        if (p == nullptr || p->enabled == enabled) {
            return;
        }
        p->enabled = enabled;
        ++s.changes;
        s.reevaluate_for_provider_change(p->group);
    }

    void Solver::emit_root(TaskSpec task) {
        auto& s = *impl;
        if (task.type >= s.type_names.size()) {
            s.host.log(LogLevel::ERROR, "director: root task of unregistered type id " + std::to_string(task.type));
            return;
        }
        Group* root = s.root_of(task.type);
        std::vector<TaskSpec> specs;
        if (task.data) {
            specs.push_back(std::move(task));
        }
        s.replace_pack(root, std::move(specs), NO_PROVIDER);
    }

    void Solver::finish_run(ProviderId provider, Pack pack) {
        auto& s     = *impl;
        Provider* p = s.provider_of(provider);
        if (p == nullptr) {
            return;
        }
        if (p->kind != ProviderKind::PROVIDE) {
            if (!pack.tasks.empty() || pack.done || pack.keep || pack.wait) {
                s.host.log(LogLevel::ERROR,
                           "director: " + std::string(p->kind == ProviderKind::START ? "Start" : "Stop") +
                               " provider " + p->name +
                               " emitted tasks; Start/Stop providers may not emit tasks, they are ignored");
            }
            return;
        }
        Group* g = p->group;
        // packs from a provider that is no longer in control are stale
        if (g->active_provider != p || !g->active_task) {
            if (!pack.tasks.empty()) {
                s.host.log(LogLevel::DEBUG, "director: ignored a pack from inactive provider " + p->name);
            }
            return;
        }
        s.accept_pack(p, std::move(pack));
    }

    void Solver::set_state(TypeId state, int value) {
        auto& s = *impl;
        auto it = s.states.find(state);
        if (it != s.states.end() && it->second == value) {
            return;
        }
        s.states[state] = value;
        ++s.changes;
        // reevaluate the groups whose When validity flipped
        std::vector<Group*> flipped;
        for (auto& p : s.providers) {
            if (p->removed) {
                continue;
            }
            for (auto& w : p->whens) {
                if (w.state != state) {
                    continue;
                }
                bool now = w.validator(value);
                if (now != w.current) {
                    w.current = now;
                    add_unique(flipped, p->group);
                }
            }
        }
        for (Group* g : flipped) {
            s.reevaluate_group(g);
        }
    }

    void Solver::wait_elapsed(WaitId id) {
        auto& s = *impl;
        for (auto& [type, g] : s.groups) {
            if (g->wait && *g->wait == id) {
                g->wait.reset();
                if (g->active_provider != nullptr && g->active_task) {
                    s.host.submit({g->active_provider->id, RunReason::WAIT, g->active_task->id, g->active_task->data});
                }
                return;
            }
        }
    }

    bool Solver::is_active(ProviderId provider) const {
        Provider* p = impl->provider_of(provider);
        return p != nullptr && p->kind == ProviderKind::PROVIDE && p->group->active_provider == p &&
               p->group->active_task != nullptr;
    }

    std::optional<RunRequest> Solver::other_trigger(ProviderId provider) const {
        if (!is_active(provider)) {
            return std::nullopt;
        }
        const Group* g = impl->provider_of(provider)->group;
        return RunRequest{provider, RunReason::OTHER_TRIGGER, g->active_task->id, g->active_task->data};
    }

    UsesInfo Solver::uses(ProviderId provider, TypeId type) const {
        auto& s     = *impl;
        Provider* p = s.provider_of(provider);
        UsesInfo info;
        auto git = s.groups.find(type);
        if (git != s.groups.end()) {
            info.done    = git->second->done;
            info.failed  = git->second->failure.has_value();
            info.failure = git->second->failure.value_or("");
        }
        if (p == nullptr) {
            return info;
        }
        for (auto& t : p->group->subtasks) {
            if (t->type == type && !t->dead) {
                const Group* y = git != s.groups.end() ? git->second.get() : nullptr;
                info.run_state = (y != nullptr && y->active_task == t) ? RunState::RUNNING : RunState::QUEUED;
                break;
            }
        }
        return info;
    }

    std::uint64_t Solver::version() const {
        return impl->changes;
    }

    DirectorState Solver::snapshot() const {
        auto& s = *impl;
        DirectorState out;
        out.version = s.changes;
        std::vector<const Group*> all;
        for (auto& [type, g] : s.roots) {
            all.push_back(g.get());
        }
        for (auto& [type, g] : s.groups) {
            all.push_back(g.get());
        }
        std::sort(all.begin(), all.end(), [](const Group* a, const Group* b) { return a->order < b->order; });
        auto task_status = [&](const Task& t) -> std::string {
            if (t.dying) {
                return "dying";
            }
            auto git = s.groups.find(t.type);
            return (git != s.groups.end() && git->second->active_task.get() == &t) ? "running" : "queued";
        };
        for (const Group* g : all) {
            DirectorState::Group dg;
            dg.type           = g->is_root ? "root:" + s.name_of(g->type) : s.name_of(g->type);
            dg.root           = g->is_root;
            auto add_provider = [&](const Provider* p, const char* kind) {
                DirectorState::Provider dp;
                dp.id      = p->id;
                dp.name    = p->name;
                dp.kind    = kind;
                dp.enabled = p->enabled;
                dp.active  = g->active_provider == p;
                for (auto& w : p->whens) {
                    dp.whens.push_back(s.name_of(w.state) + " " + w.text + (w.current ? " [true]" : " [false]"));
                }
                for (auto& c : p->causing) {
                    dp.causing.push_back(s.name_of(c.state) + " = " + std::to_string(c.value));
                }
                for (auto n : p->needs) {
                    dp.needs.push_back(s.name_of(n));
                }
                dg.providers.push_back(std::move(dp));
            };
            for (auto* p : g->starts) {
                add_provider(p, "start");
            }
            for (auto* p : g->providers) {
                add_provider(p, "provide");
            }
            for (auto* p : g->stops) {
                add_provider(p, "stop");
            }
            dg.active_task     = g->active_task ? g->active_task->id : 0;
            dg.active_provider = g->active_provider != nullptr ? g->active_provider->id : 0;
            dg.done            = g->done;
            dg.failure         = g->failure.value_or("");
            dg.pushing_task    = g->pushing_task ? g->pushing_task->id : 0;
            dg.pushed_provider = g->pushed_provider != nullptr ? g->pushed_provider->id : 0;
            dg.waiting         = g->wait.has_value();
            for (auto& t : g->subtasks) {
                if (t->dead) {
                    continue;
                }
                dg.subtasks.push_back(t->id);
                DirectorState::Task dt;
                dt.id        = t->id;
                dt.type      = s.name_of(t->type);
                dt.name      = t->name;
                dt.requester = g->is_root ? "root" : s.name_of(g->type);
                dt.priority  = t->priority;
                dt.optional  = t->optional;
                dt.status    = task_status(*t);
                for (auto* w : t->watching) {
                    dt.watching.push_back(w->is_root ? "root:" + s.name_of(w->type) : s.name_of(w->type));
                }
                out.tasks.push_back(std::move(dt));
            }
            for (auto& w : g->watchers) {
                if (!w->dead && w != g->active_task) {
                    dg.watchers.push_back(w->id);
                }
            }
            out.groups.push_back(std::move(dg));
        }
        for (auto& [type, value] : s.states) {
            out.states.push_back({s.name_of(type), value});
        }
        return out;
    }

    std::vector<std::string> Solver::check_invariants() const {
        auto& s = *impl;
        std::vector<std::string> bad;
        auto live_in_pack = [](const Group* g, const Task* t) {
            return std::any_of(
                g->subtasks.begin(), g->subtasks.end(), [&](const TaskPtr& x) { return x.get() == t && !x->dead; });
        };
        std::map<const Task*, const Group*> holder;
        for (auto& [type, g] : s.groups) {
            const std::string gname = s.name_of(type);
            if (g->active_task) {
                const Task& t = *g->active_task;
                if (t.dead) {
                    bad.push_back(gname + ": active task is dead");
                }
                if (t.type != type) {
                    bad.push_back(gname + ": active task has type " + s.name_of(t.type));
                }
                if (g->active_provider == nullptr) {
                    bad.push_back(gname + ": active task without an active provider");
                } else if (g->active_provider->group != g.get() || g->active_provider->removed) {
                    bad.push_back(gname + ": active provider does not belong to the group");
                }
                if (t.requester == nullptr || !live_in_pack(t.requester, &t)) {
                    bad.push_back(gname + ": active task " + s.describe(t) + " is not in its requester's pack");
                } else if (!t.requester->is_root && !t.requester->active_task) {
                    bad.push_back(gname + ": active task " + s.describe(t) + " has an inactive requester " +
                                  s.name_of(t.requester->type));
                }
                if (holder.count(&t) != 0) {
                    bad.push_back(gname + ": task " + s.describe(t) + " is active in two groups");
                }
                holder[&t] = g.get();
                // the provider's Whens hold unless it was pushed there
                if (g->active_provider != nullptr && !(g->pushing_task && g->pushed_provider == g->active_provider)) {
                    for (auto& w : g->active_provider->whens) {
                        if (!w.current) {
                            bad.push_back(gname + ": provider " + g->active_provider->name +
                                          " runs with an unmet When");
                        }
                    }
                }
            } else {
                if (!g->subtasks.empty()) {
                    bad.push_back(gname + ": idle group still has a pack");
                }
                if (g->pushing_task) {
                    bad.push_back(gname + ": idle group is still pushed");
                }
            }
        }
        // every task that waits is watching its target group, whose changes re-evaluate it
        auto check_pack = [&](const Group* g) {
            for (auto& t : g->subtasks) {
                if (t->dead) {
                    continue;
                }
                auto git = s.groups.find(t->type);
                if (git == s.groups.end()) {
                    bad.push_back(s.describe(*t) + ": no group for its type");
                    continue;
                }
                if (git->second->active_task != t && !contains(t->watching, git->second.get())) {
                    bad.push_back(s.describe(*t) + " waits without watching its group");
                }
            }
        };
        for (auto& [type, g] : s.roots) {
            check_pack(g.get());
        }
        for (auto& [type, g] : s.groups) {
            check_pack(g.get());
        }
        return bad;
    }

}  // namespace kestrel::director
