// SPDX-License-Identifier: MIT
// The sim role run as a program: every bad command line is refused with status 64 before anything runs; --render
// reports the pictures it really wrote; a video that cannot be written is an error printed after the results.
#include <fstream>
#include <regex>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/framework/TempFolder.hpp"
#include "kestrel/process/Child.hpp"

namespace {

    using ::testing::HasSubstr;
    using ::testing::Not;
    namespace process = kestrel::process;

    const std::filesystem::path SOURCE = KESTREL_SOURCE_DIR;

    using kestrel::testing::TempFolder;

    process::Captured sim(std::vector<std::string> args, std::optional<std::vector<std::string>> env = {}) {
        args.insert(args.begin(), KESTREL_ROLE_SIM);
        return process::capture(process::make_command(std::move(args), false, {}, {}, std::move(env)));
    }

    /// A world file without robots (the shipped world's robots left out), quick to step.
    std::filesystem::path empty_world(const std::filesystem::path& folder) {
        std::ifstream in(SOURCE / "roles/sim/config/World.yaml");
        std::ofstream out(folder / "empty.yaml");
        bool skipping = false;
        for (std::string line; std::getline(in, line);) {
            if (line.rfind("robots:", 0) == 0) {
                out << "robots: []\n";
                skipping = true;
                continue;
            }
            if (skipping && line.rfind("  -", 0) == 0) {
                continue;
            }
            skipping = false;
            out << line << "\n";
        }
        return folder / "empty.yaml";
    }

    TEST(SimRole, HelpPrintsTheOptionsWithTheirBounds) {
        const auto r = sim({"--help"});
        EXPECT_EQ(r.status.code, 0);
        EXPECT_THAT(r.out, HasSubstr("usage: sim"));
        EXPECT_THAT(r.out, HasSubstr("--seconds X"));
        EXPECT_THAT(r.out, HasSubstr("(0, 3600] s"));
        EXPECT_TRUE(r.err.empty()) << r.err;
    }

    TEST(SimRole, RefusesEveryBadCommandLineWithStatus64AndTheOption) {
        const TempFolder temp("sim_args");
        std::ofstream(temp.path / "file.txt") << "x";
        // each: the arguments, what the message must contain
        const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
            {{"--seconds", "1x"}, "sim: --seconds: expected a number of s in (0, 3600], got '1x'"},
            {{"--seconds", "abc"}, "sim: --seconds: expected a number of s in (0, 3600], got 'abc'"},
            {{"--seconds", "inf"}, "--seconds: expected a number of s in (0, 3600], got 'inf' (not a finite number)"},
            {{"--seconds", "nan"}, "got 'nan' (not a finite number)"},
            {{"--seconds", "-1"}, "got '-1'"},
            {{"--seconds", "0"}, "got '0'"},
            {{"--seconds", "3601"}, "got '3601'"},
            {{"--seconds", "1e308"}, "got '1e308'"},
            {{"--seconds", "1e-300"}, "sim: --seconds: expected at least one physics step"},
            {{"--seconds", "0.001"}, "sim: --seconds: expected at least one physics step (0.002000 s in "},
            {{"--seconds", ""}, "got ''"},
            {{"--seconds", "+5"}, "got '+5'"},
            {{"--seconds", " 5"}, "got ' 5'"},
            {{"--seconds"}, "sim: --seconds: needs a value"},
            {{"--seconds", "--fps", "5"}, "--seconds: needs a value (a number of s in (0, 3600]), got option '--fps'"},
            {{"--seconds", "1", "--seconds", "2"}, "sim: --seconds: given twice"},
            {{"--fps", "0"}, "sim: --fps: expected a number of Hz in [1, 120], got '0'"},
            {{"--fps", "1000"}, "got '1000'"},
            {{"--fps", "NaN"}, "got 'NaN'"},
            {{"--progress-every", "-1"}, "--progress-every: expected a number of s in [0, 3600]"},
            {{"--bogus"}, "sim: --bogus: unknown option"},
            {{"-s", "1"}, "sim: -s: unknown option"},
            {{"stray"}, "sim: unexpected argument 'stray'"},
            {{"--world", (temp.path / "none.yaml").string()}, "--world: expected an existing file"},
            {{"--world", temp.path.string()}, "(not a regular file)"},
            {{"--video", (temp.path / "missing/out.mp4").string()}, "--video: expected a file in an existing folder"},
            {{"--video", temp.path.string()}, "(a folder, not a file name)"},
            {{"--video", ""}, "--video: expected a file in an existing folder, got ''"},
            {{"--render", (temp.path / "file.txt").string()}, "--render: expected a folder"},
            {{"--help=yes"}, "sim: --help=yes"},
        };
        for (const auto& [args, message] : cases) {
            const auto r = sim(args);
            std::string line;
            for (const auto& a : args) {
                line += " '" + a + "'";
            }
            if (message == "sim: --help=yes") {
                EXPECT_EQ(r.status.code, 64) << line;
                continue;
            }
            EXPECT_EQ(r.status.code, 64) << line << "\n" << r.err;
            EXPECT_THAT(r.err, HasSubstr(message)) << line;
            EXPECT_THAT(r.err, HasSubstr("usage: sim")) << line;
            EXPECT_TRUE(r.out.empty()) << line << ": nothing runs on a bad command line\n" << r.out;
        }
    }

    TEST(SimRole, RenderWithoutRobotsSaysWhatItWroteAndFails) {
        const TempFolder temp("sim_render");
        const auto r = sim({"--world", empty_world(temp.path).string(), "--render", (temp.path / "pics").string()});
        EXPECT_EQ(r.status.code, 1) << r.err;
        EXPECT_THAT(r.out, HasSubstr("wrote 1 of 4 pictures"));
        EXPECT_THAT(r.out, HasSubstr("overview.png"));
        EXPECT_THAT(r.out, Not(HasSubstr("head_rgb.png")));
        EXPECT_THAT(r.err,
                    HasSubstr("not written: head_rgb.png, head_labels.png, head_depth.png (the world has no robot)"));
        EXPECT_TRUE(std::filesystem::exists(temp.path / "pics/overview.png"));
        EXPECT_FALSE(std::filesystem::exists(temp.path / "pics/head_rgb.png"));
    }

    TEST(SimRole, ARenderFolderThatCannotBeMadeIsStatus1NamingIt) {
        const TempFolder temp("sim_nodir");
        const auto r = sim({"--world", empty_world(temp.path).string(), "--render", "/proc/kestrel_no_such/pics"});
        EXPECT_EQ(r.status.code, 1) << r.err;
        EXPECT_THAT(r.err, HasSubstr("sim: --render: cannot create the folder /proc/kestrel_no_such/pics: "));
    }

    TEST(SimRole, AVideoWithAHostileNameIsWrittenAndRunsNoShell) {
        const TempFolder temp("sim_video");
        const std::filesystem::path video = temp.path / "x'; touch INJECTED; echo '.mp4";
        const auto r                      = sim(
            {"--world", empty_world(temp.path).string(), "--seconds", "0.2", "--fps", "10", "--video", video.string()});
        EXPECT_EQ(r.status.code, 0) << r.err;
        EXPECT_THAT(r.out, HasSubstr("0.2 s simulated"));
        EXPECT_THAT(r.out, HasSubstr("(3 frames)"));  // at 0, 0.1 and 0.2 s
        EXPECT_TRUE(std::filesystem::exists(video));
        EXPECT_FALSE(std::filesystem::exists("INJECTED"));
        EXPECT_FALSE(std::filesystem::exists(temp.path / "INJECTED"));
    }

    TEST(SimRole, AVideoFfmpegRefusesIsAnErrorAfterTheResults) {
        // ffmpeg knows no format for a name without an extension: it exits 1 after the first frame
        const TempFolder temp("sim_refused");
        const auto r = sim({"--world",
                            empty_world(temp.path).string(),
                            "--seconds",
                            "0.2",
                            "--video",
                            (temp.path / "it's; odd").string()});
        EXPECT_EQ(r.status.signal, 0) << "killed by a signal";
        EXPECT_EQ(r.status.code, 1) << r.err;
        EXPECT_THAT(r.out, HasSubstr("0.2 s simulated"));
        EXPECT_THAT(r.err, HasSubstr("it's; odd: video not written: ffmpeg"));
        EXPECT_THAT(r.out, Not(HasSubstr("sim: wrote")));
    }

    TEST(SimRole, WithoutFfmpegTheResultsComeFirstThenTheErrorAndStatus1) {
        const TempFolder temp("sim_noffmpeg");
        const auto r = sim({"--world",
                            empty_world(temp.path).string(),
                            "--seconds",
                            "0.2",
                            "--video",
                            (temp.path / "out.mp4").string()},
                           std::vector<std::string>{"PATH=" + (temp.path / "nothing").string()});
        EXPECT_EQ(r.status.code, 1) << r.err;
        EXPECT_FALSE(r.status.signal != 0) << "killed by a signal";
        EXPECT_THAT(r.out, HasSubstr("0.2 s simulated"));
        EXPECT_THAT(r.err, HasSubstr("ffmpeg: cannot start: No such file or directory"));
        EXPECT_THAT(r.err, HasSubstr("sim: error: " + (temp.path / "out.mp4").string() + ": video not written"));
    }

    TEST(SimRole, ProgressLinesFollowSimulatedTimeAndAreOffForShortRuns) {
        const TempFolder temp("sim_progress");
        const auto world = empty_world(temp.path).string();
        const auto on    = sim({"--world", world, "--seconds", "0.3", "--progress-every", "0.1"});
        EXPECT_EQ(on.status.code, 0) << on.err;
        const std::regex line("sim: 0\\.[123] of 0\\.3 s simulated\n");
        EXPECT_EQ(std::distance(std::sregex_iterator(on.err.begin(), on.err.end(), line), std::sregex_iterator()), 3)
            << on.err;
        const auto off = sim({"--world", world, "--seconds", "0.3"});
        EXPECT_EQ(off.status.code, 0);
        EXPECT_TRUE(off.err.empty()) << off.err;
    }

}  // namespace
