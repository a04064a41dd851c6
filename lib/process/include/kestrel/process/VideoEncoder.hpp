// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Raw RGB frames into a video file through an ffmpeg child process.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/process/Child.hpp"

namespace kestrel::process {

    /// Encodes frames of 8-bit RGB (height x width x 3) into `file` with ffmpeg (H.264 in the container the file's
    /// extension names). A failure never throws and never stops the caller's run: it is kept in error() and every
    /// later frame is dropped, so a role prints its results first and reports the video last. The file is handed to
    /// ffmpeg as one argument (no shell). `program` is the encoder looked up on PATH.
    class VideoEncoder {
    public:
        VideoEncoder(std::filesystem::path file, int width, int height, double fps, std::string program = "ffmpeg");
        ~VideoEncoder();
        VideoEncoder(const VideoEncoder&)            = delete;
        VideoEncoder& operator=(const VideoEncoder&) = delete;
        VideoEncoder(VideoEncoder&&)                 = delete;
        VideoEncoder& operator=(VideoEncoder&&)      = delete;

        /// Whether the video is still being written (no failure so far).
        [[nodiscard]] bool ok() const { return error_.empty(); }
        /// What went wrong, naming the program and the file; empty while ok().
        [[nodiscard]] const std::string& error() const { return error_; }
        /// Frames accepted so far.
        [[nodiscard]] int frames() const { return frames_; }

        /// Sends one frame of width x height x 3 bytes; false (and the error kept) when the encoder failed.
        bool write(const std::vector<std::uint8_t>& rgb);
        /// Ends the video: closes ffmpeg's input, waits for it and checks that it succeeded and the file exists.
        /// True when the video was written; idempotent.
        bool finish();

    private:
        void fail(const std::string& why);

        std::filesystem::path file_;
        std::string program_;
        std::size_t frame_bytes_ = 0;
        std::unique_ptr<Child> child_;
        std::string error_;
        int frames_    = 0;
        bool finished_ = false;
    };

}  // namespace kestrel::process
