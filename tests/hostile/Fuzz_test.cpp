// SPDX-License-Identifier: MIT
// The hostile-input fuzzer: seeded mutations of the real files through their real loaders. Every case must end in
// success or in an exception whose what() names the input file; no crash, no other exception, no allocation beyond
// the bounds below. Work per case is bounded by construction: each loader bounds its input's size, counts and
// nesting before it loops over them.
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <new>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "DrawTool.hpp"
#include "SafetyMonitor.hpp"
#include "SensorFilter.hpp"
#include "ServoHealth.hpp"
#include "Simulator.hpp"
#include "Walk.hpp"
#include "WalkToBallAndKick.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/field/FieldDescription_config.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/nugus/ServoTable.hpp"
#include "kestrel/robot/RobotLoader.hpp"
#include "kestrel/script/Script_config.hpp"
#include "kestrel/sim/WorldDescription_config.hpp"
#include "kestrel/visualmesh/Model.hpp"

#ifndef KESTREL_FUZZ_SCALE
#define KESTREL_FUZZ_SCALE 1
#endif

// ---- allocation bound: every operator new of the process is counted ------------------------------------------------

namespace {
    std::atomic<std::size_t> g_largest{0};  // the largest single request since the last reset
    std::atomic<std::size_t> g_total{0};    // bytes requested since the last reset
    // a request above this is refused (bad_alloc) so a hostile file cannot exhaust the machine; the loaders must turn
    // that into a named error, and the test fails on any request above ALLOCATION_BOUND anyway
    constexpr std::size_t REFUSE_ABOVE = std::size_t{1} << 30;

    void* counted(std::size_t size) {
        std::size_t seen = g_largest.load(std::memory_order_relaxed);
        while (size > seen && !g_largest.compare_exchange_weak(seen, size, std::memory_order_relaxed)) {
        }
        g_total.fetch_add(size, std::memory_order_relaxed);
        if (size > REFUSE_ABOVE) {
            throw std::bad_alloc();
        }
        void* p = std::malloc(size == 0 ? 1 : size);
        if (p == nullptr) {
            throw std::bad_alloc();
        }
        return p;
    }
}  // namespace

void* operator new(std::size_t size) {
    return counted(size);
}
void* operator new[](std::size_t size) {
    return counted(size);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t /*size*/) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t /*size*/) noexcept {
    std::free(p);
}

namespace kestrel::hostile::test {

    namespace fs = std::filesystem;

    /// The most one case may ask for in one request, and in all (bytes). The largest real input (the NUgus URDF,
    /// the model) is well under a MiB; the loaders' own bounds keep every request far below these.
    constexpr std::size_t ALLOCATION_BOUND = std::size_t{64} << 20;
    constexpr std::size_t TOTAL_BOUND      = std::size_t{1} << 30;

    const fs::path SOURCE{KESTREL_SOURCE_DIR};

    std::string slurp(const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    void spit(const fs::path& file, const std::string& text) {
        std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    }

    // ---- mutations
    // ---------------------------------------------------------------------------------------------------

    const std::vector<std::string> HOSTILE_NUMBERS = {"1e308",      "-1e308",      "1e999",      "99999999999999999999",
                                                      "2147483648", "-2147483649", "4294967296", "-1",
                                                      "-0",         ".nan",        "nan",        ".inf",
                                                      "-.inf",      "inf",         "0640",       "0480",
                                                      "0x10",       "+5",          "1e-320",     "0",
                                                      "1000000",    "600",         "1e9",        "-1e9",
                                                      "3.5",        "007",         "1_000",      "NaN",
                                                      "0.0000001",  "65536"};
    const std::vector<std::string> HOSTILE_SNIPPETS = {"{",
                                                       "}",
                                                       "[",
                                                       "]",
                                                       ":",
                                                       ": ",
                                                       "\n",
                                                       "\t",
                                                       "- ",
                                                       "&a ",
                                                       "*a",
                                                       "? [a, b]\n: 1\n",
                                                       "{a: 1}: 2\n",
                                                       "~",
                                                       "''",
                                                       "\"",
                                                       "'",
                                                       "#",
                                                       "!!binary ",
                                                       "<<: *a\n",
                                                       "---\n",
                                                       "...\n",
                                                       "%YAML 1.2\n",
                                                       "\xff\xfe",
                                                       std::string(1, '\0'),
                                                       "<",
                                                       ">",
                                                       "</link>",
                                                       "<link name=\"x\"/>",
                                                       "&amp;",
                                                       "<!--",
                                                       "]]>"};

    std::size_t pick(std::mt19937& rng, std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n == 0 ? 0 : n - 1)(rng);
    }

    void flip_bit(char& c, std::size_t bit) {
        c = static_cast<char>(static_cast<unsigned char>(c) ^ (1U << bit));
    }

    std::vector<std::string> lines_of(const std::string& text) {
        std::vector<std::string> lines;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) {
            lines.push_back(line);
        }
        return lines;
    }

    std::string joined(const std::vector<std::string>& lines) {
        std::string out;
        for (const auto& l : lines) {
            out += l + "\n";
        }
        return out;
    }

    // the positions of number tokens
    std::vector<std::pair<std::size_t, std::size_t>> numbers_in(const std::string& text) {
        std::vector<std::pair<std::size_t, std::size_t>> spans;
        for (std::size_t i = 0; i < text.size();) {
            const bool start =
                (std::isdigit(static_cast<unsigned char>(text[i])) != 0) ||
                (text[i] == '-' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])) != 0);
            if (start && (i == 0 || std::isalnum(static_cast<unsigned char>(text[i - 1])) == 0)) {
                std::size_t j = i + 1;
                while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) != 0 || text[j] == '.' ||
                                           text[j] == '-' || text[j] == '+')) {
                    ++j;
                }
                spans.emplace_back(i, j - i);
                i = j;
            } else {
                ++i;
            }
        }
        return spans;
    }

    /// One mutation of a text file, chosen and placed by `rng`; `kind` names it for the tallies.
    std::string mutate_text(const std::string& original, std::mt19937& rng, std::string& kind) {
        std::string text = original;
        switch (pick(rng, 9)) {
            case 0: {
                kind = "byte flip";
                for (std::size_t n = 1 + pick(rng, 3); n > 0 && !text.empty(); --n) {
                    flip_bit(text[pick(rng, text.size())], pick(rng, 8));
                }
                break;
            }
            case 1: {
                kind                 = "deletion";
                const std::size_t at = pick(rng, text.size());
                text.erase(at, 1 + pick(rng, 64));
                break;
            }
            case 2: {
                kind       = "line duplication";
                auto lines = lines_of(text);
                if (!lines.empty()) {
                    const std::size_t at = pick(rng, lines.size());
                    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(pick(rng, lines.size() + 1)), lines[at]);
                }
                text = joined(lines);
                break;
            }
            case 3: {
                kind       = "line deletion";
                auto lines = lines_of(text);
                if (!lines.empty()) {
                    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(pick(rng, lines.size())));
                }
                text = joined(lines);
                break;
            }
            case 4:
            case 5: {
                kind             = "number replacement";
                const auto spans = numbers_in(text);
                for (std::size_t n = 1 + pick(rng, 2); n > 0 && !spans.empty(); --n) {
                    const auto [at, length] = spans[pick(rng, spans.size())];
                    if (at + length <= text.size()) {
                        text.replace(at, length, HOSTILE_NUMBERS[pick(rng, HOSTILE_NUMBERS.size())]);
                    }
                }
                break;
            }
            case 6: {
                kind = "key rename";
                // the word before a ':' (YAML) or '=' (XML attribute) gets a letter changed, doubled or removed
                std::vector<std::size_t> keys;
                for (std::size_t i = 1; i < text.size(); ++i) {
                    if ((text[i] == ':' || text[i] == '=') && std::isalpha(static_cast<unsigned char>(text[i - 1]))) {
                        keys.push_back(i - 1);
                    }
                }
                if (!keys.empty()) {
                    const std::size_t at = keys[pick(rng, keys.size())];
                    switch (pick(rng, 3)) {
                        case 0:
                            text[at] = static_cast<char>('a' + pick(rng, 26));
                            break;
                        case 1:
                            text.insert(at, 1, text[at]);
                            break;
                        default:
                            text.erase(at, 1);
                    }
                }
                break;
            }
            case 7: {
                kind = "truncation";
                text.resize(pick(rng, text.size() + 1));
                break;
            }
            default: {
                kind = "insertion";
                text.insert(pick(rng, text.size() + 1), HOSTILE_SNIPPETS[pick(rng, HOSTILE_SNIPPETS.size())]);
                break;
            }
        }
        return text;
    }

    /// One mutation of a binary file (the model): flips, truncation, and hostile values over its numbers.
    std::string mutate_binary(const std::string& original, std::mt19937& rng, std::string& kind) {
        std::string bytes = original;
        const auto put    = [&](std::size_t at, const void* value, std::size_t size) {
            if (at + size <= bytes.size()) {
                std::memcpy(bytes.data() + at, value, size);
            }
        };
        switch (pick(rng, 5)) {
            case 0:
                kind = "byte flip";
                for (std::size_t n = 1 + pick(rng, 4); n > 0 && !bytes.empty(); --n) {
                    flip_bit(bytes[pick(rng, bytes.size())], pick(rng, 8));
                }
                break;
            case 1:
                kind = "truncation";
                bytes.resize(pick(rng, bytes.size() + 1));
                break;
            case 2: {
                kind                    = "integer replacement";
                const uint32_t values[] = {0U, 1U, 255U, 256U, 1025U, 65U, 0x7fffffffU, 0xffffffffU, 1000000U};
                const uint32_t v        = values[pick(rng, std::size(values))];
                put(pick(rng, std::min<std::size_t>(bytes.size(), 128)) & ~std::size_t{3}, &v, sizeof v);
                break;
            }
            case 3: {
                kind = "real replacement";
                // the header's doubles (radius, intersections, heights, max_error, max_distance) start at byte 12
                const double values[] = {0.0, -1.0, 1e-300, 1e300, std::nan(""), HUGE_VAL, 1e-9, 1000.0, 1e6};
                const double v        = values[pick(rng, std::size(values))];
                put(12 + 8 * pick(rng, 6), &v, sizeof v);
                break;
            }
            default: {
                kind                 = "duplication";
                const std::size_t at = pick(rng, bytes.size());
                bytes.insert(at, bytes.substr(at, 1 + pick(rng, 256)));
                break;
            }
        }
        return bytes;
    }

    // ---- the real files and their loaders
    // ----------------------------------------------------------------------------

    /// One real file, where a mutated copy goes, and the loader that reads it from there.
    struct Target {
        std::string name;            // for the tallies
        std::string original;        // the real file's bytes
        fs::path copy;               // where the mutated copy is written
        std::function<void()> load;  // reads `copy` (or the folder it is in) through the real loader
        bool binary = false;
    };

    template <typename T>
    std::function<void()> config_loader(const fs::path& file) {
        return [file] { (void)config::read<T>(config::Document::from_file(file)); };
    }

    class Hostile : public ::testing::Test {
    protected:
        void SetUp() override {
            dir_ = fs::temp_directory_path() / ("kestrel_hostile_" + std::to_string(::getpid()));
            fs::remove_all(dir_);
            fs::create_directories(dir_);
            // the robot folder is copied whole; one file of the copy is mutated per case
            fs::copy(SOURCE / "robot/nugus", dir_ / "nugus", fs::copy_options::recursive);
            add<module::skill::WalkFileConfig>("Walk.yaml", SOURCE / "module/skill/Walk/config/Walk.yaml");
            add<module::input::SensorFilterConfig>("SensorFilter.yaml",
                                                   SOURCE / "module/input/SensorFilter/config/SensorFilter.yaml");
            add<module::strategy::WalkToBallAndKickConfig>(
                "WalkToBallAndKick.yaml", SOURCE / "module/strategy/WalkToBallAndKick/config/WalkToBallAndKick.yaml");
            add<module::platform::SimulatorConfig>("Simulator.yaml",
                                                   SOURCE / "module/platform/Simulator/config/Simulator.yaml");
            add<module::input::ServoHealthConfig>("ServoHealth.yaml",
                                                  SOURCE / "module/input/ServoHealth/config/ServoHealth.yaml");
            add<module::strategy::SafetyMonitorConfig>(
                "SafetyMonitor.yaml", SOURCE / "module/strategy/SafetyMonitor/config/SafetyMonitor.yaml");
            add_file("World.yaml", SOURCE / "roles/sim/config/World.yaml", [](const fs::path& f) {
                return [f] { (void)sim::load_world(f); };
            });
            add_file("kidsize.yaml", SOURCE / "lib/field/data/kidsize.yaml", [](const fs::path& f) {
                return [f] { (void)field::load_field(f); };
            });
            for (const char* script : {"KickLeft.yaml", "StandUpFront.yaml", "Stand.yaml"}) {
                add_file(script, SOURCE / "robot/nugus/scripts" / script, [](const fs::path& f) {
                    return [f] { (void)script::load_script(f, nugus::SERVO_NAMES); };
                });
            }
            const fs::path robot = dir_ / "nugus";
            for (const char* file : {"robot.yaml", "servos.yaml", "camera.yaml", "nugus.urdf"}) {
                Target t{std::string("nugus/") + file, slurp(robot / file), robot / file, [robot] {
                             (void)robot::load_robot(robot);
                         }};
                targets_.push_back(std::move(t));
            }
            targets_.push_back(Target{
                "nugus.urdf (parser)", slurp(robot / "nugus.urdf"), dir_ / "parser.urdf", [f = dir_ / "parser.urdf"] {
                    (void)kinematics::parse_urdf_file(f);
                }});
            // visualmesh_draw's lens file (none is shipped: the fisheye of camera.yaml in the tool's keys)
            targets_.push_back(Target{"lens.yaml",
                                      "projection: equidistant\nwidth: 1280\nheight: 1024\nfocal_length: 412.5\n"
                                      "fov: 3.141592653589793\ncentre: [0.0, 0.0]\nk: [0.0, 0.0]\n",
                                      dir_ / "lens.yaml",
                                      [f = dir_ / "lens.yaml"] { (void)visualmesh::tool::load_lens(f.string()); }});
            // a model file made by the project's own serialiser
            std::mt19937 rng(7);
            visualmesh::MeshSetParams mesh;
            mesh.shape.kind   = visualmesh::ShapeKind::SPHERE;
            mesh.shape.radius = 0.095;
            mesh.min_height   = 0.4;
            mesh.max_height   = 0.6;
            mesh.k            = 3.0;
            mesh.max_error    = 0.25;
            mesh.max_distance = 8.0;
            const auto model  = visualmesh::random_model(
                mesh,
                {visualmesh::ClassInfo{"ball", {255, 255, 255}}, visualmesh::ClassInfo{"field", {0, 255, 0}}},
                {8, 2},
                visualmesh::Activation::SELU,
                visualmesh::Activation::SOFTMAX,
                rng);
            const auto bytes = visualmesh::serialise_model(model);
            targets_.push_back(Target{"model.vmm",
                                      std::string(bytes.begin(), bytes.end()),
                                      dir_ / "model.vmm",
                                      [f = dir_ / "model.vmm"] { (void)visualmesh::load_model(f.string()); },
                                      true});
        }
        void TearDown() override { fs::remove_all(dir_); }

        template <typename T>
        void add(const std::string& name, const fs::path& real) {
            add_file(name, real, [](const fs::path& f) { return config_loader<T>(f); });
        }
        void add_file(const std::string& name,
                      const fs::path& real,
                      const std::function<std::function<void()>(const fs::path&)>& loader) {
            const fs::path copy = dir_ / name;
            targets_.push_back(Target{name, slurp(real), copy, loader(copy)});
        }

        fs::path dir_;
        std::vector<Target> targets_;
    };

    struct Outcome {
        bool ok = false;  // success, or an exception naming the file
        std::string what;
        bool loaded = false;
    };

    // runs one case; `names` is what what() must contain
    Outcome run_case(const Target& t, const std::string& names) {
        Outcome o;
        try {
            t.load();
            o.ok     = true;
            o.loaded = true;
        } catch (const std::bad_alloc&) {
            o.what = "std::bad_alloc escaped";
        } catch (const std::exception& e) {
            o.what = e.what();
            o.ok   = o.what.find(names) != std::string::npos;
        } catch (...) {
            o.what = "a non-std exception escaped";
        }
        return o;
    }

    TEST_F(Hostile, TheRealFilesLoad) {
        for (const Target& t : targets_) {
            spit(t.copy, t.original);
            const Outcome o = run_case(t, "");
            EXPECT_TRUE(o.loaded) << t.name << ": " << o.what;
            spit(t.copy, t.original);
        }
    }

    TEST_F(Hostile, MutatedCopiesEndInSuccessOrAnErrorNamingTheFile) {
        // a robot-folder case loads the whole robot (URDF, kinematics, three YAML files): fewer of those
        constexpr int CASES_PER_TARGET       = 250 * KESTREL_FUZZ_SCALE;
        constexpr int CASES_PER_ROBOT_TARGET = 60 * KESTREL_FUZZ_SCALE;
        std::mt19937 rng(20261218);
        std::map<std::string, int> successes, named_errors, failures, by_kind;
        int cases = 0;
        for (const Target& t : targets_) {
            // a robot-folder file may be reported under any file of the folder (robot.yaml names the others)
            const std::string names = t.name.starts_with("nugus/") ? (dir_ / "nugus").string() : t.copy.string();
            const int count         = t.name.starts_with("nugus/") ? CASES_PER_ROBOT_TARGET : CASES_PER_TARGET;
            for (int i = 0; i < count; ++i) {
                std::string kind;
                const std::string mutated =
                    t.binary ? mutate_binary(t.original, rng, kind) : mutate_text(t.original, rng, kind);
                spit(t.copy, mutated);
                g_largest       = 0;
                g_total         = 0;
                const Outcome o = run_case(t, names);
                ++cases;
                ++by_kind[kind];
                if (!o.ok) {
                    ++failures[t.name];
                    ADD_FAILURE() << t.name << " after a " << kind << " (case " << i << "): " << o.what
                                  << "\n--- mutated file ---\n"
                                  << mutated.substr(0, 2000);
                } else if (o.loaded) {
                    ++successes[t.name];
                } else {
                    ++named_errors[t.name];
                }
                EXPECT_LE(g_largest.load(), ALLOCATION_BOUND) << t.name << " after a " << kind << ": one request";
                EXPECT_LE(g_total.load(), TOTAL_BOUND) << t.name << " after a " << kind << ": all requests";
            }
            spit(t.copy, t.original);
        }
        // the tallies the closing note reports
        int total_success = 0, total_named = 0, total_failed = 0;
        std::printf("hostile fuzz: %d cases (seed 20261218, %d per file, %d per robot-folder file)\n",
                    cases,
                    CASES_PER_TARGET,
                    CASES_PER_ROBOT_TARGET);
        for (const Target& t : targets_) {
            std::printf("  %-26s success %4d  named error %4d  other %d\n",
                        t.name.c_str(),
                        successes[t.name],
                        named_errors[t.name],
                        failures[t.name]);
            total_success += successes[t.name];
            total_named += named_errors[t.name];
            total_failed += failures[t.name];
        }
        std::printf("  mutations:");
        for (const auto& [kind, n] : by_kind) {
            std::printf(" %s %d;", kind.c_str(), n);
        }
        std::printf(
            "\n  total: success %d, named error %d, crash/unnamed %d\n", total_success, total_named, total_failed);
        EXPECT_EQ(total_failed, 0);
    }

}  // namespace kestrel::hostile::test
