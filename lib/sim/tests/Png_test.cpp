// SPDX-License-Identifier: MIT
#include "kestrel/sim/Png.hpp"

#include <cstdio>
#include <limits>

#include <png.h>

#include <gtest/gtest.h>

#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {
    namespace {

        // reads a PNG back with libpng: width, height, channels, bit depth and the raw rows
        struct Read {
            png_uint_32 width = 0, height = 0;
            int channels = 0, bit_depth = 0;
            std::vector<std::uint8_t> bytes;
        };
        Read read_png(const std::filesystem::path& file) {
            Read r;
            FILE* in        = std::fopen(file.c_str(), "rb");
            png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
            png_infop info  = png_create_info_struct(png);
            png_init_io(png, in);
            png_read_info(png, info);
            r.width        = png_get_image_width(png, info);
            r.height       = png_get_image_height(png, info);
            r.channels     = png_get_channels(png, info);
            r.bit_depth    = png_get_bit_depth(png, info);
            const auto row = png_get_rowbytes(png, info);
            r.bytes.resize(row * r.height);
            for (png_uint_32 j = 0; j < r.height; ++j) {
                png_read_row(png, r.bytes.data() + j * row, nullptr);
            }
            png_destroy_read_struct(&png, &info, nullptr);
            std::fclose(in);
            return r;
        }

        TEST(Png, RgbRoundTrip) {
            const auto file = std::filesystem::temp_directory_path() / "kestrel_png_test_rgb.png";
            std::vector<std::uint8_t> px(4 * 3 * 3);
            for (std::size_t i = 0; i < px.size(); ++i) {
                px[i] = static_cast<std::uint8_t>(i * 7);
            }
            write_png(file, 4, 3, 3, px);
            const auto r = read_png(file);
            EXPECT_EQ(r.width, 4U);
            EXPECT_EQ(r.height, 3U);
            EXPECT_EQ(r.channels, 3);
            EXPECT_EQ(r.bytes, px);
            std::filesystem::remove(file);
        }

        TEST(Png, DepthIsSixteenBitMillimetres) {
            CameraFrame f;
            f.width       = 3;
            f.height      = 1;
            f.depth       = {1.2345F, std::numeric_limits<float>::infinity(), 100.0F};
            const auto mm = depth_millimetres(f);
            EXPECT_EQ(mm, (std::vector<std::uint16_t>{1235, 0, 65535}));
            const auto file = std::filesystem::temp_directory_path() / "kestrel_png_test_depth.png";
            write_png16(file, 3, 1, mm);
            const auto r = read_png(file);
            EXPECT_EQ(r.bit_depth, 16);
            ASSERT_EQ(r.bytes.size(), 6U);
            EXPECT_EQ(r.bytes[0] * 256 + r.bytes[1], 1235);  // big-endian in the file
            std::filesystem::remove(file);
        }

        TEST(Png, LabelColours) {
            CameraFrame f;
            f.labels       = {static_cast<std::uint8_t>(Label::BALL), static_cast<std::uint8_t>(Label::LINE)};
            const auto rgb = colour_labels(f);
            EXPECT_EQ(rgb, (std::vector<std::uint8_t>{255, 120, 0, 255, 255, 255}));
        }

        TEST(Png, BadInputIsAnError) {
            std::vector<std::uint8_t> px(5);
            EXPECT_THROW(write_png("/tmp/x.png", 2, 2, 3, px), Error);
            std::vector<std::uint8_t> ok(12);
            EXPECT_THROW(write_png("/nonexistent/dir/x.png", 2, 2, 3, ok), Error);
        }

    }  // namespace
}  // namespace kestrel::sim
