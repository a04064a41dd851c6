// SPDX-License-Identifier: MIT
// The demo run as a program: bad command lines are refused with status 64 before anything runs; a run that does
// not kick (out of time, or its kick scripts missing) says so in its headline and exits 1; a video that cannot be
// written is an error after the results.
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/framework/TempFolder.hpp"
#include "kestrel/process/Child.hpp"

namespace {

    using ::testing::HasSubstr;
    using ::testing::Not;
    namespace process = kestrel::process;

    using kestrel::testing::TempFolder;

    process::Captured demo(std::vector<std::string> args, std::optional<std::vector<std::string>> env = {}) {
        args.insert(args.begin(), KESTREL_ROLE_DEMO);
        return process::capture(process::make_command(std::move(args), false, {}, {}, std::move(env)));
    }

    TEST(DemoRole, HelpPrintsTheOptions) {
        const auto r = demo({"-h"});
        EXPECT_EQ(r.status.code, 0);
        EXPECT_THAT(r.out, HasSubstr("usage: demo [--video FILE] [--time-limit X]"));
    }

    TEST(DemoRole, KicksAndSaysSoWithStatus0) {
        const auto r = demo({});
        EXPECT_THAT(r.out, HasSubstr("demo: stood, walked to the ball, faced the goal and kicked")) << r.out << r.err;
        EXPECT_THAT(r.out, HasSubstr("falls:           0"));
        EXPECT_EQ(r.status.code, 0) << r.out << r.err;
    }

    TEST(DemoRole, RefusesEveryBadCommandLineWithStatus64) {
        const TempFolder temp("demo_args");
        const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
            {{"--video"}, "demo: --video: needs a value (a file in an existing folder)"},
            {{"--video", (temp.path / "no/such/folder/x.mp4").string()}, "the folder '"},
            {{"--video", temp.path.string()}, "(a folder, not a file name)"},
            {{"--video", "a.mp4", "--video", "b.mp4"}, "demo: --video: given twice"},
            {{"--time-limit", "1x"}, "demo: --time-limit: expected a number of s in (0, 600], got '1x'"},
            {{"--time-limit", "inf"}, "got 'inf'"},
            {{"--time-limit", "nan"}, "got 'nan'"},
            {{"--time-limit", "0"}, "got '0'"},
            {{"--time-limit", "601"}, "got '601'"},
            {{"--fast"}, "demo: --fast: unknown option"},
            {{"out.mp4"}, "demo: unexpected argument 'out.mp4'"},
        };
        for (const auto& [args, message] : cases) {
            const auto r = demo(args);
            EXPECT_EQ(r.status.code, 64) << args.front() << "\n" << r.err;
            EXPECT_THAT(r.err, HasSubstr(message)) << args.front();
            EXPECT_THAT(r.err, HasSubstr("usage: demo")) << args.front();
            EXPECT_TRUE(r.out.empty()) << r.out;
        }
    }

    TEST(DemoRole, ARunThatDoesNotKickSaysSoAndFails) {
        const auto r = demo({"--time-limit", "0.5"});
        EXPECT_EQ(r.status.code, 1) << r.err;
        EXPECT_THAT(r.out, HasSubstr("demo: failed: did not get to kick within 0.5 s"));
        EXPECT_THAT(r.out, Not(HasSubstr("kicked")));
        EXPECT_THAT(r.out, HasSubstr("the ball was not struck"));
    }

    // the kick's script is missing: the Kick skill Fails, the play Fails with its reason, and the headline and the
    // status say the robot did not kick (it said "kicked" and the ball moved 0 m)
    TEST(DemoRole, AKickThatCannotBePlayedFailsTheDemoWithTheReason) {
        const TempFolder temp("demo_no_kick_script");
        std::filesystem::copy(std::filesystem::path(KESTREL_SOURCE_DIR) / "robot/nugus",
                              temp.path / "nugus",
                              std::filesystem::copy_options::recursive);
        for (const char* script : {"KickLeft.yaml", "KickRight.yaml"}) {
            std::filesystem::remove(temp.path / "nugus/scripts" / script);
        }
        std::vector<std::string> env;
        for (char** e = environ; *e != nullptr; ++e) {
            if (std::string(*e).rfind("KESTREL_ROBOT_DIR=", 0) != 0) {
                env.emplace_back(*e);
            }
        }
        env.push_back("KESTREL_ROBOT_DIR=" + temp.path.string());
        const auto r = demo({}, env);
        EXPECT_EQ(r.status.code, 1) << r.out << r.err;
        EXPECT_THAT(r.out, HasSubstr("demo: failed: the play could not kick (no kick script: ")) << r.out;
        EXPECT_THAT(r.out, HasSubstr("Kick")) << r.out;
        EXPECT_THAT(r.out, Not(HasSubstr("and kicked")));
        EXPECT_THAT(r.out, HasSubstr("ball travel:     0.00 m"));
    }

    TEST(DemoRole, AVideoWithAHostileNameIsWrittenAndRunsNoShell) {
        const TempFolder temp("demo_video");
        const std::filesystem::path video = temp.path / "x'; touch INJECTED; echo '.mp4";
        const auto r                      = demo({"--time-limit", "0.5", "--video", video.string()});
        EXPECT_EQ(r.status.code, 1) << r.err;  // it did not kick in 0.5 s; the video is fine
        EXPECT_THAT(r.out, HasSubstr("(13 frames)"));
        EXPECT_THAT(r.err, Not(HasSubstr("video not written")));
        EXPECT_TRUE(std::filesystem::exists(video));
        EXPECT_FALSE(std::filesystem::exists("INJECTED"));
        EXPECT_FALSE(std::filesystem::exists(temp.path / "INJECTED"));
    }

    TEST(DemoRole, WithoutFfmpegTheResultsComeFirstThenTheError) {
        const TempFolder temp("demo_noffmpeg");
        const auto r = demo({"--time-limit", "0.5", "--video", (temp.path / "out.mp4").string()},
                            std::vector<std::string>{"PATH=" + (temp.path / "nothing").string()});
        EXPECT_EQ(r.status.signal, 0) << "killed by a signal";
        EXPECT_EQ(r.status.code, 1);
        EXPECT_THAT(r.out, HasSubstr("distance walked"));
        EXPECT_THAT(r.err,
                    HasSubstr("demo: warning: " + (temp.path / "out.mp4").string() +
                              ": video not written: ffmpeg: cannot start: No such file or directory"));
        EXPECT_THAT(r.err, HasSubstr("demo: error: "));
    }

}  // namespace
