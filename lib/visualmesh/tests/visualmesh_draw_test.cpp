// SPDX-License-Identifier: MIT
// visualmesh_draw run as a program: a drawing from a written colour model succeeds; every bad number, an impossible
// camera pose, a radius that would draw for ever, options of the other mode and unknown options are refused with
// status 64 and the option named; bad files are status 1 with the file named.
#include <fstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "DrawTool.hpp"
#include "kestrel/process/Child.hpp"

namespace {

    using ::testing::HasSubstr;
    namespace process = kestrel::process;
    namespace tool    = kestrel::visualmesh::tool;

    /// A picture, a lens for it and the colour model, in a temporary folder.
    struct Inputs {
        std::filesystem::path dir =
            std::filesystem::temp_directory_path() / ("kestrel_visualmesh_draw_" + std::to_string(::getpid()));
        std::string image = (dir / "in.png").string();
        std::string lens  = (dir / "lens.yaml").string();
        std::string model = (dir / "model.vmm").string();
        std::string out   = (dir / "out.png").string();
        Inputs() {
            std::filesystem::remove_all(dir);
            std::filesystem::create_directories(dir);
            tool::RgbImage green;
            green.width  = 64;
            green.height = 48;
            green.pixels.assign(64 * 48 * 3, 0);
            for (std::size_t i = 1; i < green.pixels.size(); i += 3) {
                green.pixels[i] = 160;
            }
            tool::write_png(green, image);
            std::ofstream(lens) << "projection: rectilinear\nwidth: 64\nheight: 48\nhorizontal_fov: 1.5\n";
        }
        ~Inputs() { std::filesystem::remove_all(dir); }
        Inputs(const Inputs&)            = delete;
        Inputs& operator=(const Inputs&) = delete;
    };

    process::Captured draw(std::vector<std::string> args) {
        args.insert(args.begin(), KESTREL_VISUALMESH_DRAW);
        return process::capture(process::make_command(std::move(args)));
    }

    TEST(VisualmeshDraw, DrawsWithTheColourModel) {
        const Inputs in;
        const auto w = draw({"--write-colour-model", in.model});
        ASSERT_EQ(w.status.code, 0) << w.err;
        const auto r = draw({"--image", in.image, "--lens", in.lens, "--model", in.model, "--out", in.out});
        EXPECT_EQ(r.status.code, 0) << r.err;
        EXPECT_THAT(r.out, HasSubstr("mesh points on screen"));
        EXPECT_TRUE(std::filesystem::exists(in.out));
    }

    TEST(VisualmeshDraw, RefusesBadNumbersPosesAndModesWithStatus64) {
        const Inputs in;
        ASSERT_EQ(draw({"--write-colour-model", in.model}).status.code, 0);
        const std::vector<std::string> base = {
            "--image", in.image, "--lens", in.lens, "--model", in.model, "--out", in.out};
        auto with = [&](std::vector<std::string> extra) {
            std::vector<std::string> a = base;
            a.insert(a.end(), extra.begin(), extra.end());
            return a;
        };
        const std::string hoc_1m = "1 0 0 0  0 1 0 0  0 0 1 1  0 0 0 1";
        const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
            {with({"--radius-px", "100000"}),
             "visualmesh_draw: --radius-px: expected an integer in 0..32, got '100000'"},
            {with({"--radius-px", "2.5"}), "--radius-px: expected an integer in 0..32, got '2.5'"},
            {with({"--radius-px", "-1"}), "got '-1'"},
            {with({"--threads", "0"}), "--threads: expected an integer in 1..256, got '0'"},
            {with({"--threads", "1x"}), "got '1x'"},
            {with({"--height", "nan"}), "--height: expected a number of m in (0, 5], got 'nan'"},
            {with({"--height", "-0.5"}), "got '-0.5'"},
            {with({"--height", "2"}),
             "--height: expected a camera height inside the model's mesh heights [0.3, 1.2] m"},
            {with({"--height", "0.1"}), "inside the model's mesh heights"},
            {with({"--pitch-deg", "91"}), "--pitch-deg: expected a number of deg in [-90, 90], got '91'"},
            {with({"--pitch-deg", "inf"}), "got 'inf'"},
            {with({"--roll-deg", "1e9"}), "--roll-deg: expected a number of deg in [-180, 180]"},
            {with({"--yaw-deg", ""}), "--yaw-deg: expected a number of deg in [-180, 180], got ''"},
            {with({"--hoc", "1 0 0 0 0 1 0 0 0 0 1 nan 0 0 0 1"}), "--hoc: number 12: expected a number in"},
            {with({"--hoc", "1 0 0"}), "--hoc: expected 16 numbers (row-major 4x4), got 3"},
            {with({"--hoc", "2 0 0 0  0 1 0 0  0 0 1 1  0 0 0 1"}), "--hoc: Hoc: expected a rigid transform"},
            {with({"--hoc", "1 0 0 0  0 1 0 0  0 0 1 -1  0 0 0 1"}), "--hoc: expected a camera height inside"},
            {with({"--hoc", hoc_1m, "--height", "1"}), "--height: not used with --hoc"},
            {with({"--min-height", "0.2"}), "--min-height: not used without --write-colour-model"},
            {with({"--radius", "2"}), "visualmesh_draw: --radius: unknown option"},
            {with({"extra"}), "unexpected argument 'extra'"},
            {{"--image", in.image, "--lens", in.lens, "--model", in.model}, "--out: required"},
            {{"--image", in.image}, "--lens: required"},
            {{}, "--image: required (or --write-colour-model)"},
            {{"--image", in.image + ".none"}, "--image: expected an existing file"},
            {with({"--out", in.out}), "--out: given twice"},
            {{"--write-colour-model", in.model, "--image", in.image}, "--image: not used with --write-colour-model"},
            {{"--write-colour-model", in.model, "--min-height", "1", "--max-height", "0.5"},
             "--min-height, --max-height: expected min < max"},
            {{"--write-colour-model", in.model, "--k", "1000"}, "--k: expected a number of samples in [1, 20]"},
            {{"--write-colour-model", in.model, "--max-distance", "1e6"}, "--max-distance: expected a number of m"},
            {{"--write-colour-model", (in.dir / "no/such/model.vmm").string()},
             "--write-colour-model: expected a file "
             "in an existing folder"},
        };
        for (const auto& [args, message] : cases) {
            const auto r = draw(args);
            EXPECT_EQ(r.status.code, 64) << message << "\n" << r.err;
            EXPECT_THAT(r.err, HasSubstr(message));
            EXPECT_THAT(r.err, HasSubstr("usage: visualmesh_draw"));
        }
        EXPECT_EQ(draw(with({"--hoc", hoc_1m})).status.code, 0);
    }

    TEST(VisualmeshDraw, BadFilesAreStatus1WithTheFileNamed) {
        const Inputs in;
        ASSERT_EQ(draw({"--write-colour-model", in.model}).status.code, 0);
        std::ofstream(in.dir / "bad.vmm") << "not a model";
        const auto r =
            draw({"--image", in.image, "--lens", in.lens, "--model", (in.dir / "bad.vmm").string(), "--out", in.out});
        EXPECT_EQ(r.status.code, 1) << r.err;
        EXPECT_THAT(r.err, HasSubstr("bad.vmm"));
        std::ofstream(in.dir / "small.yaml") << "projection: rectilinear\nwidth: 32\nheight: 48\nhorizontal_fov: 1.5\n";
        const auto s = draw(
            {"--image", in.image, "--lens", (in.dir / "small.yaml").string(), "--model", in.model, "--out", in.out});
        EXPECT_EQ(s.status.code, 1) << s.err;
        EXPECT_THAT(s.err, HasSubstr("the image is 64x48 but the lens"));
    }

    TEST(VisualmeshDraw, HelpListsTheBounds) {
        const auto r = draw({"--help"});
        EXPECT_EQ(r.status.code, 0);
        EXPECT_THAT(r.out, HasSubstr("--radius-px N"));
        EXPECT_THAT(r.out, HasSubstr("0..32")) << r.out;
    }

}  // namespace
