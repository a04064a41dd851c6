// SPDX-License-Identifier: MIT
#include "kestrel/script/Script_config.hpp"

#include <algorithm>

#include "kestrel/config/Config.hpp"

namespace kestrel::script {

    namespace {
        constexpr std::size_t MAX_FRAMES  = 1000;  ///< a script of 1000 frames plays for minutes
        constexpr std::size_t MAX_TARGETS = 64;    ///< more servos than any kid-size robot has

        /// A target as written, before its servo name is resolved (the path names it in errors).
        struct RawTarget {
            std::string servo;
            double position = 0.0;
            double gain     = 1.0;
            double torque   = 1.0;
            std::string path;
        };
        struct RawFrame {
            double duration = 1.0;
            std::vector<RawTarget> targets;
        };
        struct RawScript {
            std::vector<RawFrame> frames;
        };

        void read(config::Reader& r, RawTarget& t) {
            t.path = r.path();
            if (!r.has("servo")) {
                r.fail("servo", "missing (every target names its servo)");
            }
            if (!r.has("position")) {
                r.fail("position", "missing (rad)");
            }
            // torque is the one optional key: a target left out of it holds full torque (1.0)
            r.field("servo", t.servo)
                .field("position", t.position, config::Range{-6.3, 6.3}, "rad")
                .field("gain", t.gain, config::Range{0.0, 1.0})
                .optional("torque", t.torque, config::Range{0.0, 1.0});
        }
        void read(config::Reader& r, RawFrame& f) {
            if (!r.has("duration")) {
                r.fail("duration", "missing (s)");
            }
            // a frame sets each servo at most once; a script plays for at most MAX_FRAMES frames
            r.field("duration", f.duration, config::Range{0.001, 60.0}, "s").list("targets", f.targets, MAX_TARGETS);
        }
        void read(config::Reader& r, RawScript& s) {
            if (!r.has("frames")) {
                r.fail("frames", "missing (a script is a list of frames)");
            }
            r.list("frames", s.frames, MAX_FRAMES);
        }

        std::string known_names(std::span<const std::string_view> names) {
            std::string out;
            for (std::string_view n : names) {
                out += (out.empty() ? "" : ", ") + std::string(n);
            }
            return out;
        }
    }  // namespace

    Script read_script(const config::Document& document,
                       std::span<const std::string_view> servo_names,
                       std::string name) {
        const RawScript raw = config::read<RawScript>(document);
        if (raw.frames.empty()) {
            throw config::Error(document.origin("frames"), "frames", "expected at least one frame");
        }
        // resolve servo names to indices, naming the offending key if one is unknown
        Script script;
        script.name = std::move(name);
        for (const RawFrame& rf : raw.frames) {
            Frame f;
            f.duration = std::chrono::duration<double>(rf.duration);
            for (const RawTarget& rt : rf.targets) {
                const auto it = std::find(servo_names.begin(), servo_names.end(), rt.servo);
                if (it == servo_names.end()) {
                    const std::string key = rt.path + ".servo";
                    throw config::Error(document.origin(key),
                                        key,
                                        "unknown servo '" + rt.servo + "' (known: " + known_names(servo_names) + ")");
                }
                f.targets.push_back(
                    Target{static_cast<std::size_t>(it - servo_names.begin()), rt.position, rt.gain, rt.torque});
            }
            script.frames.push_back(std::move(f));
        }
        return script;
    }

    Script load_script(const std::filesystem::path& file, std::span<const std::string_view> servo_names) {
        return read_script(config::Document::from_file(file), servo_names, file.stem().string());
    }

    std::filesystem::path find_script(std::string_view name, std::span<const std::filesystem::path> directories) {
        std::string tried;
        for (const std::filesystem::path& dir : directories) {
            std::filesystem::path file = dir / (std::string(name) + ".yaml");
            if (std::filesystem::exists(file)) {
                return file;
            }
            tried += (tried.empty() ? "" : ", ") + file.string();
        }
        throw config::Error(std::string(name) + ".yaml", "", "script not found (looked in: " + tried + ")");
    }

}  // namespace kestrel::script
