// SPDX-License-Identifier: MIT
#include "kestrel/process/VideoEncoder.hpp"

#include <csignal>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/framework/TempFolder.hpp"

namespace kestrel::process {
    namespace {

        using ::testing::HasSubstr;

        using kestrel::testing::TempFolder;

        bool have_ffmpeg() {
            return run(make_command({"ffmpeg", "-version"}, false, "/dev/null", "/dev/null", {})).success();
        }

        std::vector<std::uint8_t> frame(int i) {
            return std::vector<std::uint8_t>(16 * 16 * 3, static_cast<std::uint8_t>(i * 20));
        }

        TEST(VideoEncoder, AMissingEncoderIsAnErrorNotACrash) {
            const TempFolder temp("video_missing");
            VideoEncoder video(temp.path / "out.mp4", 16, 16, 25.0, "kestrel-no-such-ffmpeg");
            EXPECT_FALSE(video.ok());
            EXPECT_THAT(video.error(), HasSubstr("out.mp4: video not written: kestrel-no-such-ffmpeg: cannot start"));
            EXPECT_FALSE(video.write(frame(0)));
            EXPECT_FALSE(video.finish());
        }

        TEST(VideoEncoder, AnEncoderThatExitsAtOnceIsReportedWithItsStatus) {
            const TempFolder temp("video_false");
            VideoEncoder video(temp.path / "out.mp4", 16, 16, 25.0, "false");
            // frames may or may not be taken before it has ended; either way the run goes on and the status shows
            for (int i = 0; i < 2000 && video.write(frame(i)); ++i) {
            }
            EXPECT_FALSE(video.finish());
            EXPECT_THAT(video.error(), HasSubstr("false"));
            EXPECT_THAT(video.error(), HasSubstr("exited with status 1"));
        }

        TEST(VideoEncoder, WritesAVideoWithFfmpeg) {
            if (!have_ffmpeg()) {
                GTEST_SKIP() << "ffmpeg is not installed (./b setup installs it)";
            }
            const TempFolder temp("video_ok");
            VideoEncoder video(temp.path / "out.mp4", 16, 16, 25.0);
            for (int i = 0; i < 10; ++i) {
                ASSERT_TRUE(video.write(frame(i))) << video.error();
            }
            EXPECT_TRUE(video.finish()) << video.error();
            EXPECT_EQ(video.frames(), 10);
            EXPECT_GT(std::filesystem::file_size(temp.path / "out.mp4"), 0U);
        }

        TEST(VideoEncoder, AHostileFileNameIsOnlyAFileName) {
            if (!have_ffmpeg()) {
                GTEST_SKIP() << "ffmpeg is not installed (./b setup installs it)";
            }
            const TempFolder temp("video_hostile");
            // relative to the test's working folder: a shell, if one ran, would touch INJECTED there
            const std::filesystem::path injected = "INJECTED";
            ASSERT_FALSE(std::filesystem::exists(injected));
            const std::filesystem::path file = temp.path / "x'; touch INJECTED; echo 'it''s;.mp4";
            VideoEncoder video(file, 16, 16, 25.0);
            for (int i = 0; i < 3; ++i) {
                video.write(frame(i));
            }
            EXPECT_TRUE(video.finish()) << video.error();
            EXPECT_TRUE(std::filesystem::exists(file));
            EXPECT_FALSE(std::filesystem::exists(injected)) << "a shell ran";
        }

        TEST(VideoEncoder, AFolderThatDoesNotExistFailsWithoutKillingTheCaller) {
            if (!have_ffmpeg()) {
                GTEST_SKIP() << "ffmpeg is not installed (./b setup installs it)";
            }
            const TempFolder temp("video_nofolder");
            VideoEncoder video(temp.path / "missing" / "out.mp4", 16, 16, 25.0);
            // ffmpeg opens its output after the first frame arrives and then gives up; this process must survive
            for (int i = 0; i < 2000 && video.write(frame(i)); ++i) {
            }
            EXPECT_FALSE(video.finish());
            EXPECT_THAT(video.error(), HasSubstr("missing/out.mp4: video not written: ffmpeg"));
        }

        TEST(VideoEncoder, AFrameOfTheWrongSizeIsRefused) {
            const TempFolder temp("video_size");
            VideoEncoder video(temp.path / "out.mp4", 16, 16, 25.0, "cat");
            EXPECT_FALSE(video.write(std::vector<std::uint8_t>(10)));
            EXPECT_THAT(video.error(), HasSubstr("has 10 bytes, expected 768"));
            EXPECT_FALSE(video.finish());
        }

    }  // namespace
}  // namespace kestrel::process
