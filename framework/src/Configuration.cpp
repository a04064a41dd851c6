// SPDX-License-Identifier: MIT
#include "kestrel/framework/Configuration.hpp"

#include <fstream>
#include <sstream>

namespace kestrel {

    ConfigurationService::ConfigurationService(PowerPlant& plant) : plant_(plant) {}

    ConfigurationService::~ConfigurationService() {
        stop();
    }

    void ConfigurationService::set_layers(ConfigurationLayers layers) {
        const std::lock_guard lock(mutex_);
        layers_ = std::move(layers);
    }

    ConfigurationLayers ConfigurationService::layers() const {
        const std::lock_guard lock(mutex_);
        return layers_;
    }

    void ConfigurationService::set_search_path(std::vector<std::filesystem::path> folders) {
        const std::lock_guard lock(mutex_);
        search_path_ = std::move(folders);
    }

    std::vector<std::filesystem::path> ConfigurationService::search_path() const {
        const std::lock_guard lock(mutex_);
        return search_path_;
    }

    namespace {
        std::filesystem::path choose_root(const ConfigurationLayers& l,
                                          const std::vector<std::filesystem::path>& search_path,
                                          const std::filesystem::path& file) {
            if (search_path.empty()) {
                return l.root;
            }
            // the first folder that holds the default wins; without one the first folder reports it missing
            for (const auto& folder : search_path) {
                std::error_code error;
                if (std::filesystem::is_regular_file(folder / file, error)) {
                    return folder;
                }
            }
            return search_path.front();
        }
    }  // namespace

    std::filesystem::path ConfigurationService::root_for(const std::filesystem::path& file) const {
        return choose_root(layers(), search_path(), file);
    }

    std::vector<std::filesystem::path> ConfigurationService::files_for(const std::filesystem::path& file) const {
        const ConfigurationLayers l      = layers();
        const std::filesystem::path root = choose_root(l, search_path(), file);
        // every layer stays within the chosen root, so one module's overrides never land on another's default
        std::vector<std::filesystem::path> files{root / file};
        for (const std::string* layer : {&l.platform, &l.robot, &l.role}) {
            if (!layer->empty()) {
                files.push_back(root / *layer / file);
            }
        }
        return files;
    }

    std::vector<std::filesystem::path> ConfigurationService::resolve(const std::filesystem::path& file) const {
        std::vector<std::filesystem::path> files = files_for(file);
        std::error_code error;
        if (std::filesystem::exists(files.front(), error)) {
            return files;  // a directory or unreadable default is reported by the loader, under its path
        }
        std::vector<std::filesystem::path> folders = search_path();
        if (folders.empty()) {
            folders.push_back(layers().root);
        }
        std::string looked;
        for (const auto& folder : folders) {
            looked += (looked.empty() ? "" : ", ") + folder.string();
        }
        throw config::Error(file.string(), "", "not found; looked in: " + looked + " (the default layer must exist)");
    }

    ConfigurationService::Stamp ConfigurationService::stamp(const std::filesystem::path& file) {
        Stamp s;
        std::error_code error;
        s.exists = std::filesystem::is_regular_file(file, error);
        if (!s.exists) {
            return s;
        }
        s.modified = std::filesystem::last_write_time(file, error);
        // content too, so an edit within the file system's time granularity is still seen; a file too large to be a
        // configuration is stamped by its size (its reload reports it)
        const auto size = std::filesystem::file_size(file, error);
        if (error || size > config::MAX_FILE_BYTES) {
            s.content_hash = static_cast<std::size_t>(size);
            return s;
        }
        std::ifstream in(file, std::ios::binary);
        std::ostringstream content;
        content << in.rdbuf();
        s.content_hash = std::hash<std::string>{}(content.str());
        return s;
    }

    void ConfigurationService::watch(Reaction& reaction,
                                     std::vector<std::filesystem::path> files,
                                     std::function<void()> reload) {
        Watch w{&reaction, std::move(files), {}, std::move(reload)};
        for (const auto& f : w.files) {
            w.stamps.push_back(stamp(f));
        }
        const std::lock_guard lock(mutex_);
        watches_.push_back(std::move(w));
        // a threaded plant watches by itself; a stepped one only when told (reproducible runs)
        if (plant_.mode() == PlantMode::THREADED && !watcher_.joinable() && !stopping_) {
            watcher_ = std::thread([this] { watcher_loop(); });
        }
    }

    void ConfigurationService::forget(const Reaction& reaction) {
        const std::lock_guard poll_lock(poll_mutex_);
        const std::lock_guard lock(mutex_);
        std::erase_if(watches_, [&](const Watch& w) { return w.reaction == &reaction; });
    }

    int ConfigurationService::poll() {
        // one poll at a time; reloads run outside the list lock (they log and schedule)
        const std::lock_guard poll_lock(poll_mutex_);
        std::vector<std::function<void()>> reloads;
        {
            const std::lock_guard lock(mutex_);
            for (auto& w : watches_) {
                bool changed = false;
                for (std::size_t i = 0; i < w.files.size(); ++i) {
                    Stamp now = stamp(w.files[i]);
                    if (!(now == w.stamps[i])) {
                        w.stamps[i] = now;
                        changed     = true;
                    }
                }
                if (changed) {
                    reloads.push_back(w.reload);
                }
            }
        }
        for (auto& reload : reloads) {
            reload();
        }
        return static_cast<int>(reloads.size());
    }

    void ConfigurationService::stop() {
        {
            const std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        if (watcher_.joinable()) {
            watcher_.join();
        }
    }

    void ConfigurationService::watcher_loop() {
        std::unique_lock lock(mutex_);
        while (!stopping_) {
            wake_.wait_for(lock, layers_.poll_period);
            if (stopping_) {
                break;
            }
            lock.unlock();
            poll();
            lock.lock();
        }
    }

    namespace detail {

        config::Document load_layers(const std::vector<std::filesystem::path>& files) {
            std::error_code error;
            if (files.empty()) {
                throw config::Error("", "", "no configuration files given");
            }
            if (!std::filesystem::exists(files.front(), error)) {
                throw config::Error(files.front().string(), "", "missing; the default layer must exist");
            }
            return config::Document::layered(files);
        }

    }  // namespace detail

}  // namespace kestrel
