// SPDX-License-Identifier: MIT
// The simulator role: builds the world of roles/sim/config/World.yaml, gives each robot a stepped plant with the
// Simulator platform module and runs them in lock-step with physics.
//
//   sim [--world FILE] [--render DIR] [--seconds S] [--video FILE.mp4] [--fps F] [--progress-every S]
//
// --render DIR writes the first robot's head camera (RGB, labels, 16-bit depth in mm) and an overview picture as
// PNG after one simulated second; --seconds S runs S simulated seconds; --video records the overview camera by
// piping frames to ffmpeg. Options, bounds and exit codes: `sim --help`, lib/cli/README.md.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "Lockstep.hpp"
#include "Simulator.hpp"
#include "kestrel/cli/Parser.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/nugus/SimRobot.hpp"
#include "kestrel/process/VideoEncoder.hpp"
#include "kestrel/sim/Png.hpp"
#include "kestrel/sim/WorldDescription_config.hpp"

namespace {

    using namespace kestrel;

    /// s, the longest run one command asks for (about 15 min of wall time at 4x real time)
    constexpr double MAX_SECONDS = 3600.0;
    /// s, a run this long (or any run on a terminal) reports progress unless told otherwise
    constexpr double LONG_RUN = 60.0;
    /// s, simulated time between two progress lines of a long run
    constexpr double PROGRESS_PERIOD = 10.0;
    /// s, the run recorded when --video is given without --seconds
    constexpr double VIDEO_SECONDS = 10.0;

    struct Options {
        std::filesystem::path world = std::filesystem::path(KESTREL_SOURCE_DIR) / "roles/sim/config/World.yaml";
        std::filesystem::path render;
        std::filesystem::path video;
        std::optional<double> seconds;
        double fps = 30.0;
        std::optional<double> progress_every;
    };

    void declare(cli::Parser& p, Options& o) {
        p.path("--world", o.world, cli::PathKind::INPUT_FILE, "world description (YAML)")
            .default_text("roles/sim/config/World.yaml");
        p.path("--render",
               o.render,
               cli::PathKind::OUTPUT_FOLDER,
               "write the first robot's head camera (RGB, labels, depth) and the overview as PNG after 1 s");
        p.real("--seconds", o.seconds, cli::Range{0.0, MAX_SECONDS, true, false}, "s", "simulated seconds to run")
            .default_text("none, 10 with --video");
        p.path("--video", o.video, cli::PathKind::OUTPUT_FILE, "record the overview camera through ffmpeg");
        p.real("--fps", o.fps, cli::Range{1.0, 120.0}, "Hz", "video frame rate").default_text("30");
        p.real("--progress-every",
               o.progress_every,
               cli::Range{0.0, MAX_SECONDS},
               "s",
               "simulated seconds between progress lines on stderr, 0 for none")
            .default_text("10 on a terminal or for runs over 60 s, else none");
    }

    /// The pictures of --render after a settling second; returns false (after saying why) unless all were written.
    bool render_pictures(const std::filesystem::path& folder,
                         sim::World& world,
                         sim::Renderer& renderer,
                         module::platform::Lockstep& lockstep) {
        std::error_code ec;
        std::filesystem::create_directories(folder, ec);
        if (ec) {
            throw std::runtime_error("--render: cannot create the folder " + folder.string() + ": " + ec.message());
        }
        lockstep.run_for(1.0);
        std::vector<std::string> written;
        std::vector<std::string> failed;
        auto write = [&](const std::string& name, const std::function<void(const std::filesystem::path&)>& save) {
            try {
                save(folder / name);
                written.push_back(name);
            } catch (const std::exception& e) {
                failed.push_back(name + " (" + e.what() + ")");
            }
        };
        if (world.robot_count() > 0) {
            const auto f = renderer.render_camera(0);
            write("head_rgb.png", [&](const auto& file) { sim::write_png(file, f.width, f.height, 3, f.rgb); });
            write("head_labels.png",
                  [&](const auto& file) { sim::write_png(file, f.width, f.height, 3, sim::colour_labels(f)); });
            write("head_depth.png",
                  [&](const auto& file) { sim::write_png16(file, f.width, f.height, sim::depth_millimetres(f)); });
        } else {
            failed.emplace_back("head_rgb.png, head_labels.png, head_depth.png (the world has no robot)");
        }
        const auto overview = renderer.render_overview();
        write("overview.png",
              [&](const auto& file) { sim::write_png(file, overview.width, overview.height, 3, overview.rgb); });
        // say exactly what is there
        std::string list;
        for (const auto& w : written) {
            list += (list.empty() ? "" : ", ") + w;
        }
        std::cout << "sim: wrote " << written.size() << " of 4 pictures to " << folder << (list.empty() ? "" : ": ")
                  << list << "\n";
        for (const auto& f : failed) {
            std::cerr << "sim: --render: not written: " << f << "\n";
        }
        return failed.empty();
    }

    int run(const Options& o) {
        // the world: YAML description, the NUgus from robot/nugus, robots without joints get the stand pose
        sim::WorldDescription description = sim::load_world(o.world);
        description.robot                 = nugus::sim_robot();
        for (auto& r : description.robots) {
            if (r.joints.empty()) {
                r.joints = nugus::stand_pose();
            }
        }
        // a run shorter than one physics step would simulate nothing and report success
        if (o.seconds && *o.seconds < description.timestep) {
            throw cli::UsageError("--seconds: expected at least one physics step (" +
                                  std::to_string(description.timestep) + " s in " + o.world.string() + "), got " +
                                  std::to_string(*o.seconds));
        }
        sim::World world(description);
        sim::Renderer renderer(world);

        // one stepped plant per robot, each with its platform module
        std::vector<std::unique_ptr<PowerPlant>> plants;
        module::platform::Lockstep lockstep(world);
        for (int i = 0; i < world.robot_count(); ++i) {
            auto plant = std::make_unique<PowerPlant>(PowerPlant::stepped());
            plant->extension<ConfigurationService>().set_layers(ConfigurationLayers{
                std::filesystem::path(KESTREL_SOURCE_DIR) / "module/platform/Simulator/config", "sim", "", "sim"});
            plant->install<module::platform::Simulator>(world, i, &renderer);
            plant->start();
            lockstep.add(*plant);
            plants.push_back(std::move(plant));
        }
        std::cout << "sim: " << world.robot_count() << " robots on a " << description.field.length << " x "
                  << description.field.width << " m field, timestep " << description.timestep * 1000.0 << " ms\n";

        int status = cli::EXIT_OK;
        if (!o.render.empty() && !render_pictures(o.render, world, renderer, lockstep)) {
            status = cli::EXIT_FAILED;
        }

        // a run, optionally recorded
        const double seconds = o.seconds.value_or(o.video.empty() ? 0.0 : VIDEO_SECONDS);
        if (seconds > 0.0) {
            std::unique_ptr<process::VideoEncoder> video;
            if (!o.video.empty()) {
                video = std::make_unique<process::VideoEncoder>(
                    o.video, description.overview_width, description.overview_height, o.fps);
                if (!video->ok()) {
                    std::cerr << "sim: warning: " << video->error() << "; the run goes on without it\n";
                }
            }
            // progress by simulated time, so that the lines a run prints do not depend on the machine
            const double progress =
                o.progress_every.value_or(::isatty(STDERR_FILENO) == 1 || seconds > LONG_RUN ? PROGRESS_PERIOD : 0.0);
            const double start        = world.time();
            double next_progress      = start + progress;
            const double frame_period = 1.0 / o.fps;
            double next_frame         = start;
            const auto wall_start     = std::chrono::steady_clock::now();
            lockstep.run_for(seconds, [&] {
                if (video && video->ok() && world.time() + 1e-9 >= next_frame) {
                    video->write(renderer.render_overview().rgb);
                    next_frame += frame_period;
                }
                if (progress > 0.0 && world.time() + 1e-9 >= next_progress) {
                    std::fprintf(stderr, "sim: %g of %g s simulated\n", next_progress - start, seconds);
                    next_progress += progress;
                }
            });
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
            std::cout << "sim: " << seconds << " s simulated in " << wall << " s (" << seconds / wall
                      << "x real time)\n";
            for (int i = 0; i < world.robot_count(); ++i) {
                const auto t = world.Hft(i).translation();
                std::cout << "sim: " << description.robots[static_cast<std::size_t>(i)].prefix << " torso at "
                          << t.transpose() << " m\n";
            }
            // the results are out; now the video's fate
            if (video && video->finish()) {
                std::cout << "sim: wrote " << o.video << " (" << video->frames() << " frames)\n";
            } else if (video) {
                std::cerr << "sim: error: " << video->error() << "\n";
                status = cli::EXIT_FAILED;
            }
        }
        for (auto& p : plants) {
            p->shutdown();
        }
        return status;
    }

}  // namespace

int main(int argc, char** argv) {
    Options options;
    cli::Parser parser("sim", "The simulated world with its robots in lock-step with physics; pictures and videos.");
    declare(parser, options);
    return cli::run_main(parser, argc, argv, [&] { return run(options); });
}
