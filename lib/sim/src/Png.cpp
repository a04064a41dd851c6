// SPDX-License-Identifier: MIT
#include "kestrel/sim/Png.hpp"

#include <cmath>
#include <cstdio>

#include <png.h>

#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {

    namespace {

        void write(const std::filesystem::path& file,
                   int width,
                   int height,
                   int colour_type,
                   int bit_depth,
                   const std::uint8_t* rows,
                   std::size_t row_bytes) {
            FILE* out = std::fopen(file.c_str(), "wb");
            if (out == nullptr) {
                throw Error(file.string() + ": cannot open for writing");
            }
            png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
            png_infop info  = png == nullptr ? nullptr : png_create_info_struct(png);
            if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
                png_destroy_write_struct(&png, &info);
                std::fclose(out);
                throw Error(file.string() + ": libpng failed to write the image");
            }
            png_init_io(png, out);
            png_set_IHDR(png,
                         info,
                         static_cast<png_uint_32>(width),
                         static_cast<png_uint_32>(height),
                         bit_depth,
                         colour_type,
                         PNG_INTERLACE_NONE,
                         PNG_COMPRESSION_TYPE_DEFAULT,
                         PNG_FILTER_TYPE_DEFAULT);
            png_write_info(png, info);
            // PNG stores 16-bit samples big-endian
            if (bit_depth == 16) {
                png_set_swap(png);
            }
            for (int j = 0; j < height; ++j) {
                png_write_row(png, rows + static_cast<std::size_t>(j) * row_bytes);
            }
            png_write_end(png, nullptr);
            png_destroy_write_struct(&png, &info);
            std::fclose(out);
        }

    }  // namespace

    void write_png(
        const std::filesystem::path& file, int width, int height, int channels, std::span<const std::uint8_t> pixels) {
        if ((channels != 1 && channels != 3) || pixels.size() != static_cast<std::size_t>(width) *
                                                                     static_cast<std::size_t>(height) *
                                                                     static_cast<std::size_t>(channels)) {
            throw Error(file.string() + ": image size does not match " + std::to_string(width) + "x" +
                        std::to_string(height) + "x" + std::to_string(channels));
        }
        write(file,
              width,
              height,
              channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
              8,
              pixels.data(),
              static_cast<std::size_t>(width) * channels);
    }

    void write_png16(const std::filesystem::path& file, int width, int height, std::span<const std::uint16_t> pixels) {
        if (pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
            throw Error(file.string() + ": image size does not match " + std::to_string(width) + "x" +
                        std::to_string(height));
        }
        write(file,
              width,
              height,
              PNG_COLOR_TYPE_GRAY,
              16,
              reinterpret_cast<const std::uint8_t*>(pixels.data()),
              static_cast<std::size_t>(width) * 2);
    }

    std::vector<std::uint8_t> colour_labels(const CameraFrame& frame) {
        static constexpr std::uint8_t COLOURS[6][3] = {
            {0, 0, 0}, {30, 140, 40}, {255, 255, 255}, {255, 120, 0}, {255, 230, 0}, {200, 0, 200}};
        std::vector<std::uint8_t> rgb(frame.labels.size() * 3);
        for (std::size_t i = 0; i < frame.labels.size(); ++i) {
            const auto l = std::min<std::size_t>(frame.labels[i], 5);
            for (std::size_t c = 0; c < 3; ++c) {
                rgb[3 * i + c] = COLOURS[l][c];
            }
        }
        return rgb;
    }

    std::vector<std::uint16_t> depth_millimetres(const CameraFrame& frame) {
        std::vector<std::uint16_t> mm(frame.depth.size());
        for (std::size_t i = 0; i < frame.depth.size(); ++i) {
            const float d = frame.depth[i];
            mm[i] = std::isfinite(d) ? static_cast<std::uint16_t>(std::min(65535.0F, std::round(d * 1000.0F))) : 0;
        }
        return mm;
    }

}  // namespace kestrel::sim
