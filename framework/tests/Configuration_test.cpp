// SPDX-License-Identifier: MIT
#include "kestrel/framework/Configuration.hpp"

#include <atomic>
#include <fstream>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>

#include "kestrel/framework/Reactor.hpp"

using namespace std::chrono_literals;
using namespace kestrel;
namespace fs = std::filesystem;

namespace {

    struct Nested {
        int x = 0;
        int y = 0;
    };
    void read(config::Reader& r, Nested& n) {
        r.field("x", n.x).field("y", n.y);
    }

    struct StepConfig {
        double height = 0.05;  // m
        Nested nested;
        std::vector<int> list;
        std::string name = "default";
    };
    void read(config::Reader& r, StepConfig& c) {
        r.field("height", c.height, config::Range{0.0, 0.2}, "m")
            .object("nested", c.nested)
            .list("list", c.list)
            .field("name", c.name);
    }

    /// a fresh folder per test under the system temp dir
    class ConfigDir {
    public:
        explicit ConfigDir(const std::string& name)
            : root_(fs::temp_directory_path() / ("kestrel_config_test_" + name + "_" + std::to_string(::getpid()))) {
            fs::remove_all(root_);
            fs::create_directories(root_);
        }
        ~ConfigDir() { fs::remove_all(root_); }
        void write(const fs::path& rel, const std::string& text) const {
            fs::create_directories((root_ / rel).parent_path());
            std::ofstream(root_ / rel) << text;
        }
        const fs::path& root() const { return root_; }

    private:
        fs::path root_;
    };

    class Walk : public Reactor {
    public:
        explicit Walk(Environment env) : Reactor(std::move(env)) {
            on<Configuration<StepConfig>>("Walk.yaml").then("configure", [this](const StepConfig& c) {
                const std::lock_guard lock(mutex);
                seen.push_back(c);
            });
        }
        std::vector<StepConfig> snapshot() {
            const std::lock_guard lock(mutex);
            return seen;
        }
        std::mutex mutex;
        std::vector<StepConfig> seen;
    };

    class LogCatcher : public Reactor {
    public:
        explicit LogCatcher(Environment env) : Reactor(std::move(env)) {
            on<Trigger<LogMessage>>().then([this](const LogMessage& m) { messages.push_back(m); });
        }
        std::vector<LogMessage> messages;
    };

    ConfigurationLayers layers(const ConfigDir& dir) {
        ConfigurationLayers l;
        l.root     = dir.root();
        l.platform = "sim";
        l.robot    = "nugus1";
        l.role     = "soccer";
        return l;
    }

    void write_layers(const ConfigDir& dir) {
        dir.write("Walk.yaml", "height: 0.05\nnested: {x: 1, y: 2}\nlist: [1, 2, 3]\nname: base\n");
        dir.write("sim/Walk.yaml", "nested: {y: 5}\n");
        dir.write("nugus1/Walk.yaml", "list: [9]\n");
        dir.write("soccer/Walk.yaml", "height: 0.07\n");
    }
}  // namespace

TEST(Configuration, LayersMergeMapsAndReplaceScalarsAndSequences) {
    const ConfigDir dir("merge");
    write_layers(dir);
    PowerPlant plant(PowerPlant::stepped());
    plant.extension<ConfigurationService>().set_layers(layers(dir));
    auto& walk = plant.install<Walk>();
    // the callback ran once while installing
    ASSERT_EQ(walk.seen.size(), 1U);
    const StepConfig& c = walk.seen[0];
    EXPECT_DOUBLE_EQ(c.height, 0.07);  // role overrides the default
    EXPECT_EQ(c.nested.x, 1);          // map merge keeps the default's x
    EXPECT_EQ(c.nested.y, 5);          // and takes the platform's y
    EXPECT_EQ(c.list, std::vector<int>{9});
    EXPECT_EQ(c.name, "base");
}

TEST(Configuration, ANullInAnOverrideIsAnErrorNamingTheOverride) {
    const ConfigDir dir("null");
    write_layers(dir);
    dir.write("soccer/Walk.yaml", "name: ~\n");
    PowerPlant plant(PowerPlant::stepped());
    plant.extension<ConfigurationService>().set_layers(layers(dir));
    try {
        plant.install<Walk>();
        FAIL() << "a key without a value must not load";
    } catch (const config::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir.root() / "soccer/Walk.yaml").string() + ": name: no value; expected a string");
    }
}

TEST(Configuration, AnIncompleteDefaultIsAnErrorNamingTheMissingKey) {
    const ConfigDir dir("incomplete");
    dir.write("Walk.yaml", "height: 0.05\nnested: {x: 1}\nlist: []\nname: base\n");
    PowerPlant plant(PowerPlant::stepped());
    plant.extension<ConfigurationService>().set_layers(ConfigurationLayers{dir.root(), "", "", "", 200ms});
    try {
        plant.install<Walk>();
        FAIL() << "a default layer without every key must not load";
    } catch (const config::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir.root() / "Walk.yaml").string() + ": nested.y: missing; expected an integer");
    }
    dir.write("Walk.yaml", "");
    EXPECT_THROW(plant.install<Walk>(), config::Error);
}

TEST(Configuration, ADefaultThatIsADirectoryIsAnError) {
    const ConfigDir dir("directory");
    fs::create_directories(dir.root() / "Walk.yaml");
    PowerPlant plant(PowerPlant::stepped());
    plant.extension<ConfigurationService>().set_layers(ConfigurationLayers{dir.root(), "", "", "", 200ms});
    try {
        plant.install<Walk>();
        FAIL() << "a directory must not read as an empty file";
    } catch (const config::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir.root() / "Walk.yaml").string() + ": is a directory, expected a YAML file");
    }
}

TEST(Configuration, DeletingTheDefaultDuringReloadKeepsTheRunningValues) {
    const ConfigDir dir("deleted");
    write_layers(dir);
    PowerPlant plant(PowerPlant::stepped());
    auto& service = plant.extension<ConfigurationService>();
    service.set_layers(layers(dir));
    auto& log  = plant.install<LogCatcher>();
    auto& walk = plant.install<Walk>();
    plant.start();
    fs::remove(dir.root() / "Walk.yaml");
    EXPECT_EQ(service.poll(), 1);
    plant.run_until_idle();
    ASSERT_EQ(walk.seen.size(), 1U);  // no reaction ran with built-in values
    EXPECT_DOUBLE_EQ(walk.seen[0].height, 0.07);
    ASSERT_FALSE(log.messages.empty());
    EXPECT_EQ(log.messages.back().level, ERROR);
    EXPECT_NE(log.messages.back().text.find((dir.root() / "Walk.yaml").string() + ": missing"), std::string::npos)
        << log.messages.back().text;
    EXPECT_NE(log.messages.back().text.find("keeping the running values"), std::string::npos);
    // an override deleted is a plain reload without it
    write_layers(dir);
    EXPECT_EQ(service.poll(), 1);
    plant.run_until_idle();
    ASSERT_EQ(walk.seen.size(), 2U);
    fs::remove(dir.root() / "soccer/Walk.yaml");
    EXPECT_EQ(service.poll(), 1);
    plant.run_until_idle();
    ASSERT_EQ(walk.seen.size(), 3U);
    EXPECT_DOUBLE_EQ(walk.seen[2].height, 0.05);
}

TEST(Configuration, EditingAnOverrideReRunsTheReactionOnceWithMergedValues) {
    const ConfigDir dir("reload");
    write_layers(dir);
    PowerPlant plant(PowerPlant::stepped());
    auto& service = plant.extension<ConfigurationService>();
    service.set_layers(layers(dir));
    auto& walk = plant.install<Walk>();
    plant.start();
    EXPECT_EQ(service.poll(), 0);  // nothing changed
    dir.write("nugus1/Walk.yaml", "list: [4, 5]\nnested: {x: 8}\n");
    EXPECT_EQ(service.poll(), 1);
    plant.run_until_idle();
    ASSERT_EQ(walk.seen.size(), 2U);
    EXPECT_EQ(walk.seen[1].list, (std::vector<int>{4, 5}));
    EXPECT_EQ(walk.seen[1].nested.x, 8);
    EXPECT_EQ(walk.seen[1].nested.y, 5);
    EXPECT_DOUBLE_EQ(walk.seen[1].height, 0.07);
    EXPECT_EQ(service.poll(), 0);
    plant.run_until_idle();
    EXPECT_EQ(walk.seen.size(), 2U);
}

TEST(Configuration, ABadFileAtInstallIsAnErrorNamingFileAndKey) {
    const ConfigDir dir("bad_install");
    dir.write("Walk.yaml", "height: 0.05\nnested: {x: 1, y: 2}\nlist: []\nname: base\nhieght: 0.1\n");
    PowerPlant plant(PowerPlant::stepped());
    plant.extension<ConfigurationService>().set_layers(ConfigurationLayers{dir.root(), "", "", "", 200ms});
    try {
        plant.install<Walk>();
        FAIL() << "a typo'd key must not load";
    } catch (const config::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("Walk.yaml"), std::string::npos) << what;
        EXPECT_NE(what.find("hieght"), std::string::npos) << what;
    }
    dir.write("Walk.yaml", "height: 1.5\n");
    try {
        plant.install<Walk>();
        FAIL() << "an out-of-range value must not load";
    } catch (const config::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("Walk.yaml: height: expected 0 .. 0.2 m, got 1.5"), std::string::npos) << what;
    }
}

TEST(Configuration, ABadEditIsLoggedAndTheOldValuesStay) {
    const ConfigDir dir("bad_reload");
    write_layers(dir);
    PowerPlant plant(PowerPlant::stepped());
    auto& service = plant.extension<ConfigurationService>();
    service.set_layers(layers(dir));
    auto& log  = plant.install<LogCatcher>();
    auto& walk = plant.install<Walk>();
    plant.start();
    dir.write("soccer/Walk.yaml", "height: fast\n");
    EXPECT_EQ(service.poll(), 1);
    plant.run_until_idle();
    EXPECT_EQ(walk.seen.size(), 1U);
    ASSERT_FALSE(log.messages.empty());
    const LogMessage& m = log.messages.back();
    EXPECT_EQ(m.level, ERROR);
    EXPECT_EQ(m.reactor, "(anonymous namespace)::Walk");
    EXPECT_NE(m.text.find("soccer/Walk.yaml"), std::string::npos) << m.text;
    EXPECT_NE(m.text.find("height"), std::string::npos) << m.text;
    // fixing it reloads again
    dir.write("soccer/Walk.yaml", "height: 0.1\n");
    EXPECT_EQ(service.poll(), 1);
    plant.run_until_idle();
    ASSERT_EQ(walk.seen.size(), 2U);
    EXPECT_DOUBLE_EQ(walk.seen[1].height, 0.1);
}

TEST(Configuration, AMissingDefaultIsAnErrorNamingTheFolderSearched) {
    const ConfigDir dir("missing");
    PowerPlant plant(PowerPlant::stepped());
    auto& service = plant.extension<ConfigurationService>();
    service.set_layers(ConfigurationLayers{dir.root(), "", "", "", 200ms});
    try {
        plant.install<Walk>();
        FAIL() << "a missing default must not fall back to built-in values";
    } catch (const config::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "Walk.yaml: not found; looked in: " + dir.root().string() + " (the default layer must exist)");
    }
}

TEST(Configuration, AThreadedPlantWatchesByItself) {
    const ConfigDir dir("threaded");
    write_layers(dir);
    PowerPlant plant;
    auto& service         = plant.extension<ConfigurationService>();
    ConfigurationLayers l = layers(dir);
    l.poll_period         = 10ms;
    service.set_layers(l);
    auto& walk = plant.install<Walk>();
    std::thread runner([&] { plant.start(); });
    dir.write("sim/Walk.yaml", "nested: {y: 6}\n");
    const auto end = std::chrono::steady_clock::now() + 10s;
    while (walk.snapshot().size() < 2 && std::chrono::steady_clock::now() < end) {
        std::this_thread::sleep_for(5ms);
    }
    plant.shutdown();
    runner.join();
    const auto seen = walk.snapshot();
    ASSERT_GE(seen.size(), 2U);
    EXPECT_EQ(seen.back().nested.y, 6);
}

TEST(Configuration, UnbindingStopsWatching) {
    const ConfigDir dir("unbind");
    write_layers(dir);
    PowerPlant plant(PowerPlant::stepped());
    auto& service = plant.extension<ConfigurationService>();
    service.set_layers(layers(dir));
    auto& walk = plant.install<Walk>();
    plant.start();
    for (auto& h : walk.reactions()) {
        h.unbind();
    }
    dir.write("sim/Walk.yaml", "nested: {y: 7}\n");
    EXPECT_EQ(service.poll(), 0);
}

// ---- search path ----------------------------------------------------------------------------------------------------

TEST(Configuration, TheFirstSearchPathFolderHoldingTheDefaultIsTheRootOfAllItsLayers) {
    const ConfigDir dir("search");
    // "empty" holds no Walk.yaml; "walk" holds its default and a platform override; "late" holds another default
    // and a role override that must not be mixed in
    dir.write("empty/Other.yaml", "height: 0.2\n");
    dir.write("walk/Walk.yaml", "height: 0.05\nnested: {x: 1, y: 2}\nlist: []\nname: walk\n");
    dir.write("walk/sim/Walk.yaml", "nested: {y: 8}\n");
    dir.write("late/Walk.yaml", "height: 0.15\nname: late\n");
    dir.write("late/soccer/Walk.yaml", "height: 0.19\n");
    PowerPlant plant(PowerPlant::stepped());
    auto& service         = plant.extension<ConfigurationService>();
    ConfigurationLayers l = layers(dir);
    l.root                = dir.root() / "unused";
    service.set_layers(l);
    service.set_search_path({dir.root() / "empty", dir.root() / "walk", dir.root() / "late"});
    EXPECT_EQ(service.root_for("Walk.yaml"), dir.root() / "walk");
    EXPECT_EQ(service.files_for("Walk.yaml"),
              (std::vector<fs::path>{dir.root() / "walk/Walk.yaml",
                                     dir.root() / "walk/sim/Walk.yaml",
                                     dir.root() / "walk/nugus1/Walk.yaml",
                                     dir.root() / "walk/soccer/Walk.yaml"}));
    auto& walk = plant.install<Walk>();
    ASSERT_EQ(walk.seen.size(), 1U);
    EXPECT_EQ(walk.seen[0].name, "walk");
    EXPECT_DOUBLE_EQ(walk.seen[0].height, 0.05);  // "late"'s role override is not applied
    EXPECT_EQ(walk.seen[0].nested.x, 1);
    EXPECT_EQ(walk.seen[0].nested.y, 8);
    // a file found under the chosen root is watched there
    plant.start();
    dir.write("walk/soccer/Walk.yaml", "height: 0.11\n");
    EXPECT_EQ(service.poll(), 1);
    plant.run_until_idle();
    ASSERT_EQ(walk.seen.size(), 2U);
    EXPECT_DOUBLE_EQ(walk.seen[1].height, 0.11);
}

TEST(Configuration, ASearchPathWithoutTheDefaultReportsEveryFolderSearched) {
    const ConfigDir dir("search_missing");
    dir.write("b/Other.yaml", "height: 0.2\n");
    PowerPlant plant(PowerPlant::stepped());
    auto& service = plant.extension<ConfigurationService>();
    service.set_layers(ConfigurationLayers{dir.root(), "", "", "", 200ms});
    service.set_search_path({dir.root() / "a", dir.root() / "b"});
    try {
        plant.install<Walk>();
        FAIL() << "a missing default must not load";
    } catch (const config::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "Walk.yaml: not found; looked in: " + (dir.root() / "a").string() + ", " +
                      (dir.root() / "b").string() + " (the default layer must exist)");
    }
}

TEST(Configuration, AnEmptySearchPathKeepsTheSingleRoot) {
    const ConfigDir dir("search_empty");
    PowerPlant plant(PowerPlant::stepped());
    auto& service = plant.extension<ConfigurationService>();
    service.set_layers(ConfigurationLayers{dir.root(), "sim", "", "", 200ms});
    EXPECT_EQ(service.root_for("Walk.yaml"), dir.root());
    EXPECT_EQ(service.files_for("Walk.yaml"),
              (std::vector<fs::path>{dir.root() / "Walk.yaml", dir.root() / "sim/Walk.yaml"}));
}
