// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/config/Config.hpp"
#include "kestrel/framework/PowerPlant.hpp"
#include "kestrel/framework/Reaction.hpp"

namespace kestrel {

    /// Where a module's configuration file is looked for, in layer order (later layers override earlier ones):
    /// `<root>/<file>` (the default, holding every key) -> `<root>/<platform>/<file>` -> `<root>/<robot>/<file>` ->
    /// `<root>/<role>/<file>`. Empty names skip their layer.
    /// ConfigurationService::set_search_path can replace `root` by several folders.
    struct ConfigurationLayers {
        std::filesystem::path root = "config";
        std::string platform;  ///< "sim" or "real"
        std::string robot;     ///< e.g. "nugus1"
        std::string role;      ///< the binary, e.g. "soccer"
        /// How often a threaded plant's watcher looks at the files (real time).
        std::chrono::milliseconds poll_period{200};
    };

    /// The per-plant configuration service behind the Configuration word: the layer settings and the file watcher.
    ///
    /// Set the layers before installing modules: `plant.extension<ConfigurationService>().set_layers({...})`.
    /// In THREADED mode a watcher thread polls the files; in STEPPED mode nothing changes by itself (a stepped run
    /// stays reproducible) and a test calls poll().
    class ConfigurationService {
    public:
        explicit ConfigurationService(PowerPlant& plant);
        ConfigurationService(const ConfigurationService&)            = delete;
        ConfigurationService& operator=(const ConfigurationService&) = delete;
        ~ConfigurationService();

        void set_layers(ConfigurationLayers layers);
        [[nodiscard]] ConfigurationLayers layers() const;
        /// Read files from several roots instead of `layers().root`: for each file the first folder of `folders` that
        /// holds `<folder>/<file>` (the default) is the root of all that file's layers (`<folder>/<platform>/<file>`
        /// ...); layers are never mixed across folders. When none holds it, binding the file is an Error naming every
        /// folder searched. An empty list (the default) means the single `layers().root`. Typical use:
        /// each module's own config folder, e.g. `{"module/platform/Simulator/config", "module/skill/Walk/config"}`.
        void set_search_path(std::vector<std::filesystem::path> folders);
        [[nodiscard]] std::vector<std::filesystem::path> search_path() const;
        /// The root `file` is read from: the first search-path folder holding it, else the first folder (or `root`).
        [[nodiscard]] std::filesystem::path root_for(const std::filesystem::path& file) const;
        /// The layer files of `file` (existing or not), in order, all under root_for(file).
        [[nodiscard]] std::vector<std::filesystem::path> files_for(const std::filesystem::path& file) const;
        /// The layer files of `file` whose default exists; otherwise throws config::Error naming `file` and every
        /// folder searched ("Walk.yaml: not found; looked in: a, b (the default layer must exist)").
        [[nodiscard]] std::vector<std::filesystem::path> resolve(const std::filesystem::path& file) const;

        /// Look at every watched file now; each watch whose files changed (content or modification time, created or
        /// removed) reloads and, if that succeeds, re-runs its reaction. Returns the number of reloads attempted.
        int poll();
        /// Stop the watcher thread (the plant calls this before destroying reactors).
        void stop();

        /// For the Configuration word: watch `files` for `reaction`; `reload` re-reads them (it logs its own errors).
        void watch(Reaction& reaction, std::vector<std::filesystem::path> files, std::function<void()> reload);
        void forget(const Reaction& reaction);

    private:
        struct Stamp {
            bool exists = false;
            std::filesystem::file_time_type modified;
            std::size_t content_hash            = 0;
            bool operator==(const Stamp&) const = default;
        };
        struct Watch {
            const Reaction* reaction;
            std::vector<std::filesystem::path> files;
            std::vector<Stamp> stamps;
            std::function<void()> reload;
        };
        static Stamp stamp(const std::filesystem::path& file);
        void watcher_loop();

        PowerPlant& plant_;
        mutable std::mutex mutex_;
        ConfigurationLayers layers_;
        std::vector<std::filesystem::path> search_path_;
        std::vector<Watch> watches_;
        std::mutex poll_mutex_;
        std::condition_variable wake_;
        bool stopping_ = false;
        std::thread watcher_;
    };

    namespace detail {
        /// Reads the layers of one file (`files` from ConfigurationService::files_for). The default must exist and
        /// give every key; a missing default, a parse error or a failed check throws config::Error naming the file,
        /// the key path and what was expected.
        config::Document load_layers(const std::vector<std::filesystem::path>& files);
    }  // namespace detail

    /// The Configuration word, written with the extension hooks alone:
    /// `on<Configuration<WalkConfig>>("Walk.yaml").then([this](const WalkConfig& c) { ... })`.
    ///
    /// T is a typed config struct with a `void read(config::Reader&, T&)` found by ADL. bind() reads the layered
    /// file (ConfigurationLayers) and runs the callback once, inline, while the reactor is being installed; a missing
    /// or bad file makes install() throw config::Error ("config/Walk.yaml: step.height: expected 0 .. 0.2 m, got
    /// 1.5"). When a layer file changes the callback runs again with the new merged values; a reload that fails (the
    /// default deleted, a parse error, a failed check) is logged (ERROR, naming file and key) and the running values
    /// stay. get() supplies `const T&`.
    template <typename T>
    struct Configuration {
        struct State {
            std::mutex mutex;
            std::shared_ptr<const T> current;
        };

        static void bind(BindContext& ctx, const std::filesystem::path& file) {
            auto& service      = ctx.plant.template extension<ConfigurationService>();
            auto files         = service.resolve(file);
            State& state       = ctx.template make_state<State>();
            state.current      = std::make_shared<const T>(config::read<T>(detail::load_layers(files)));
            Reaction* reaction = &ctx.reaction;
            PowerPlant* plant  = &ctx.plant;
            service.watch(ctx.reaction, files, [plant, reaction, files] {
                // reload: a bad edit is logged and the old values stay
                std::shared_ptr<const T> next;
                try {
                    next = std::make_shared<const T>(config::read<T>(detail::load_layers(files)));
                } catch (const std::exception& e) {
                    plant->emit_log(
                        ERROR,
                        ERROR,
                        reaction->reactor_name(),
                        std::string("configuration reload failed, keeping the running values: ") + e.what());
                    return;
                }
                {
                    State* s = reaction->state<State>();
                    const std::lock_guard lock(s->mutex);
                    s->current = next;
                }
                plant->schedule(*reaction, Emission{type_key<Configuration<T>>(), next});
            });
            ctx.after_bind([](Reaction& r) {
                State* s = r.state<State>();
                std::shared_ptr<const T> first;
                {
                    const std::lock_guard lock(s->mutex);
                    first = s->current;
                }
                r.powerplant().schedule(r, Emission{type_key<Configuration<T>>(), first}, true);
            });
        }

        static std::shared_ptr<const T> get(const TaskContext& ctx) {
            if (ctx.emission != nullptr && ctx.emission->type == type_key<Configuration<T>>()) {
                return std::static_pointer_cast<const T>(ctx.emission->data);
            }
            State* s = ctx.reaction.state<State>();
            const std::lock_guard lock(s->mutex);
            return s->current;
        }

        static void unbind(Reaction& reaction) {
            reaction.powerplant().extension<ConfigurationService>().forget(reaction);
        }
    };

}  // namespace kestrel
