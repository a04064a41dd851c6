// SPDX-License-Identifier: MIT
#include "kestrel/process/VideoEncoder.hpp"

#include <array>
#include <charconv>
#include <system_error>

namespace kestrel::process {

    VideoEncoder::VideoEncoder(std::filesystem::path file, int width, int height, double fps, std::string program)
        : file_(std::move(file)), program_(std::move(program)) {
        if (width <= 0 || height <= 0 || !(fps > 0.0)) {
            fail("a frame of " + std::to_string(width) + "x" + std::to_string(height) + " at " + std::to_string(fps) +
                 " fps cannot be encoded");
            return;
        }
        frame_bytes_ = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
        std::array<char, 32> rate{};
        const auto r = std::to_chars(rate.data(), rate.data() + rate.size(), fps);
        // "-i -": frames on stdin; "--" is not understood by ffmpeg, so a file name starting with '-' is made
        // relative ("./-x.mp4") to keep it from reading as an option
        std::filesystem::path out = file_;
        if (out.is_relative() && out.string().rfind('-', 0) == 0) {
            out = std::filesystem::path(".") / out;
        }
        Command command = make_command({program_,
                                        "-hide_banner",
                                        "-loglevel",
                                        "error",
                                        "-y",
                                        "-f",
                                        "rawvideo",
                                        "-pix_fmt",
                                        "rgb24",
                                        "-s",
                                        std::to_string(width) + "x" + std::to_string(height),
                                        "-r",
                                        std::string(rate.data(), r.ptr),
                                        "-i",
                                        "-",
                                        "-c:v",
                                        "libx264",
                                        "-preset",
                                        "veryfast",
                                        "-pix_fmt",
                                        "yuv420p",
                                        out.string()},
                                       true);
        try {
            child_ = std::make_unique<Child>(command);
        } catch (const Error& e) {
            fail(e.what());
        }
    }

    VideoEncoder::~VideoEncoder() {
        finish();
    }

    void VideoEncoder::fail(const std::string& why) {
        if (error_.empty()) {
            error_ = file_.string() + ": video not written: " + why;
        }
    }

    bool VideoEncoder::write(const std::vector<std::uint8_t>& rgb) {
        if (!ok() || finished_) {
            return false;
        }
        if (rgb.size() != frame_bytes_) {
            fail("frame " + std::to_string(frames_) + " has " + std::to_string(rgb.size()) + " bytes, expected " +
                 std::to_string(frame_bytes_));
            return false;
        }
        if (!child_->write(rgb.data(), rgb.size())) {
            // the encoder gave up: say how it ended
            const Status s = child_->wait();
            fail(program_ + " " + child_->input_error() + " after " + std::to_string(frames_) + " frame(s) and " +
                 s.describe());
            return false;
        }
        ++frames_;
        return true;
    }

    bool VideoEncoder::finish() {
        if (finished_) {
            return ok();
        }
        finished_ = true;
        if (child_) {
            const Status s = child_->wait();
            if (!s.success()) {
                fail(program_ + " " + s.describe());
            }
        }
        if (ok()) {
            std::error_code ec;
            if (!std::filesystem::is_regular_file(file_, ec) || std::filesystem::file_size(file_, ec) == 0) {
                fail(program_ + " succeeded but left no file");
            } else if (frames_ == 0) {
                fail("no frames were recorded");
            }
        }
        return ok();
    }

}  // namespace kestrel::process
