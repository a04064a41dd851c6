// SPDX-License-Identifier: MIT
// The simulator role: builds the world of roles/sim/config/World.yaml, gives each robot a stepped plant with the
// Simulator platform module and runs them in lock-step with physics.
//
//   sim [--world FILE] [--render DIR] [--seconds N] [--video FILE.mp4] [--fps F]
//
// --render DIR writes the first robot's head camera (RGB, labels, 16-bit depth in mm) and an overview picture as
// PNG after one simulated second; --seconds N runs N simulated seconds; --video records the overview camera by
// piping frames to ffmpeg.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "Lockstep.hpp"
#include "Simulator.hpp"
#include "kestrel/config/Config.hpp"
#include "kestrel/framework/Configuration.hpp"
#include "kestrel/nugus/SimRobot.hpp"
#include "kestrel/sim/Error.hpp"
#include "kestrel/sim/Png.hpp"
#include "kestrel/sim/WorldDescription_config.hpp"

namespace {

    using namespace kestrel;

    struct Options {
        std::filesystem::path world = std::filesystem::path(KESTREL_SOURCE_DIR) / "roles/sim/config/World.yaml";
        std::filesystem::path render;
        std::filesystem::path video;
        double seconds = 0.0;
        double fps     = 30.0;
    };

    Options parse(int argc, char** argv) {
        Options o;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            auto value          = [&]() -> std::string {
                if (i + 1 >= argc) {
                    throw std::invalid_argument(a + " needs a value");
                }
                return argv[++i];
            };
            if (a == "--world") {
                o.world = value();
            } else if (a == "--render") {
                o.render = value();
            } else if (a == "--video") {
                o.video = value();
            } else if (a == "--seconds") {
                o.seconds = std::stod(value());
            } else if (a == "--fps") {
                o.fps = std::stod(value());
            } else if (a == "--help" || a == "-h") {
                std::cout << "sim [--world FILE] [--render DIR] [--seconds N] [--video FILE.mp4] [--fps F]\n";
                std::exit(0);
            } else {
                throw std::invalid_argument("unknown argument '" + a + "' (try --help)");
            }
        }
        if (!(o.fps > 0.0) || o.seconds < 0.0) {
            throw std::invalid_argument("--fps must be positive and --seconds not negative");
        }
        if (!o.video.empty() && o.seconds <= 0.0) {
            o.seconds = 10.0;
        }
        return o;
    }

    // frames of the overview camera into ffmpeg's stdin as raw RGB
    class Video {
    public:
        Video(const std::filesystem::path& file, int width, int height, double fps) {
            const std::string command = "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                                        std::to_string(width) + "x" + std::to_string(height) + " -r " +
                                        std::to_string(fps) + " -i - -c:v libx264 -preset veryfast -pix_fmt yuv420p '" +
                                        file.string() + "'";
            pipe_ = popen(command.c_str(), "w");
            if (pipe_ == nullptr) {
                throw sim::Error("cannot start ffmpeg (is it installed?)");
            }
        }
        ~Video() {
            if (pipe_ != nullptr) {
                pclose(pipe_);
            }
        }
        Video(const Video&)            = delete;
        Video& operator=(const Video&) = delete;
        void write(const sim::CameraFrame& f) {
            if (std::fwrite(f.rgb.data(), 1, f.rgb.size(), pipe_) != f.rgb.size()) {
                throw sim::Error("ffmpeg stopped accepting frames");
            }
        }
        int close() {
            const int status = pclose(pipe_);
            pipe_            = nullptr;
            return status;
        }

    private:
        FILE* pipe_ = nullptr;
    };

    int run(const Options& o) {
        // the world: YAML description, the NUgus from robot/nugus, robots without joints get the stand pose
        sim::WorldDescription description = sim::load_world(o.world);
        description.robot                 = nugus::sim_robot();
        for (auto& r : description.robots) {
            if (r.joints.empty()) {
                r.joints = nugus::stand_pose();
            }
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

        // pictures after a settling second
        if (!o.render.empty()) {
            std::filesystem::create_directories(o.render);
            lockstep.run_for(1.0);
            if (world.robot_count() > 0) {
                const auto f = renderer.render_camera(0);
                sim::write_png(o.render / "head_rgb.png", f.width, f.height, 3, f.rgb);
                sim::write_png(o.render / "head_labels.png", f.width, f.height, 3, sim::colour_labels(f));
                sim::write_png16(o.render / "head_depth.png", f.width, f.height, sim::depth_millimetres(f));
            }
            const auto overview = renderer.render_overview();
            sim::write_png(o.render / "overview.png", overview.width, overview.height, 3, overview.rgb);
            std::cout << "sim: wrote head_rgb.png, head_labels.png, head_depth.png (mm), overview.png to " << o.render
                      << "\n";
        }

        // a run, optionally recorded
        if (o.seconds > 0.0) {
            std::unique_ptr<Video> video;
            if (!o.video.empty()) {
                if (o.video.has_parent_path()) {
                    std::filesystem::create_directories(o.video.parent_path());
                }
                video =
                    std::make_unique<Video>(o.video, description.overview_width, description.overview_height, o.fps);
            }
            const double frame_period = 1.0 / o.fps;
            double next_frame         = world.time();
            const auto wall_start     = std::chrono::steady_clock::now();
            lockstep.run_for(o.seconds, [&] {
                if (video && world.time() + 1e-9 >= next_frame) {
                    video->write(renderer.render_overview());
                    next_frame += frame_period;
                }
            });
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
            std::cout << "sim: " << o.seconds << " s simulated in " << wall << " s (" << o.seconds / wall
                      << "x real time)\n";
            for (int i = 0; i < world.robot_count(); ++i) {
                const auto t = world.Hft(i).translation();
                std::cout << "sim: " << description.robots[static_cast<std::size_t>(i)].prefix << " torso at "
                          << t.transpose() << " m\n";
            }
            if (video && video->close() != 0) {
                throw sim::Error("ffmpeg failed to write " + o.video.string());
            }
            if (video) {
                std::cout << "sim: wrote " << o.video << "\n";
            }
        }
        for (auto& p : plants) {
            p->shutdown();
        }
        return 0;
    }

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(parse(argc, argv));
    } catch (const std::exception& e) {
        std::cerr << "sim: " << e.what() << "\n";
        return 1;
    }
}
