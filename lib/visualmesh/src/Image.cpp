// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Image.hpp"

#include <algorithm>
#include <cmath>

namespace kestrel::visualmesh {

    namespace {

        constexpr float INV_255 = 1.0F / 255.0F;

        bool is_bayer(PixelFormat f) {
            return f == PixelFormat::BAYER_RGGB || f == PixelFormat::BAYER_GRBG || f == PixelFormat::BAYER_GBRG ||
                   f == PixelFormat::BAYER_BGGR;
        }

        // colour (0 R, 1 G, 2 B) of the photosite at (x, y) of a Bayer pattern
        int bayer_colour(PixelFormat f, int x, int y) {
            static constexpr int PATTERNS[4][4] = {{0, 1, 1, 2}, {1, 0, 2, 1}, {1, 2, 0, 1}, {2, 1, 1, 0}};
            const int p                         = static_cast<int>(f) - static_cast<int>(PixelFormat::BAYER_RGGB);
            return PATTERNS[p][(y & 1) * 2 + (x & 1)];
        }

        // mirror an index into [0, n) keeping its parity, so the Bayer colour of the mirrored site matches
        int mirror(int i, int n) {
            if (i < 0) {
                return -i;
            }
            if (i >= n) {
                return 2 * (n - 1) - i;
            }
            return i;
        }

        // the RGB of one pixel; Bayer sites get the two missing colours from the mean of their 3x3 neighbours
        std::array<float, 3> pixel_rgb(const ImageView& im, int x, int y) {
            const uint8_t* row = im.data + static_cast<std::ptrdiff_t>(y) * im.row_bytes();
            switch (im.format) {
                case PixelFormat::RGB: {
                    const uint8_t* p = row + 3 * x;
                    return {p[0] * INV_255, p[1] * INV_255, p[2] * INV_255};
                }
                case PixelFormat::RGBA: {
                    const uint8_t* p = row + 4 * x;
                    return {p[0] * INV_255, p[1] * INV_255, p[2] * INV_255};
                }
                case PixelFormat::BGR: {
                    const uint8_t* p = row + 3 * x;
                    return {p[2] * INV_255, p[1] * INV_255, p[0] * INV_255};
                }
                case PixelFormat::BGRA: {
                    const uint8_t* p = row + 4 * x;
                    return {p[2] * INV_255, p[1] * INV_255, p[0] * INV_255};
                }
                case PixelFormat::GREY: {
                    const float v = row[x] * INV_255;
                    return {v, v, v};
                }
                default:
                    break;
            }
            std::array<float, 3> sum{0.0F, 0.0F, 0.0F};
            std::array<int, 3> count{0, 0, 0};
            const int own = bayer_colour(im.format, x, y);
            for (int dy = -1; dy <= 1; ++dy) {
                const int yy     = mirror(y + dy, im.height);
                const uint8_t* r = im.data + static_cast<std::ptrdiff_t>(yy) * im.row_bytes();
                for (int dx = -1; dx <= 1; ++dx) {
                    const int xx = mirror(x + dx, im.width);
                    const int c  = bayer_colour(im.format, xx, yy);
                    if (c != own) {
                        sum[c] += r[xx];
                        ++count[c];
                    }
                }
            }
            std::array<float, 3> out{};
            for (int c = 0; c < 3; ++c) {
                out[c] = c == own ? row[x] * INV_255 : sum[c] / static_cast<float>(count[c]) * INV_255;
            }
            return out;
        }

    }  // namespace

    int bytes_per_pixel(PixelFormat format) {
        switch (format) {
            case PixelFormat::RGB:
            case PixelFormat::BGR:
                return 3;
            case PixelFormat::RGBA:
            case PixelFormat::BGRA:
                return 4;
            default:
                return 1;
        }
    }

    const char* to_string(PixelFormat format) {
        switch (format) {
            case PixelFormat::RGB:
                return "RGB";
            case PixelFormat::RGBA:
                return "RGBA";
            case PixelFormat::BGR:
                return "BGR";
            case PixelFormat::BGRA:
                return "BGRA";
            case PixelFormat::GREY:
                return "GREY";
            case PixelFormat::BAYER_RGGB:
                return "BAYER_RGGB";
            case PixelFormat::BAYER_GRBG:
                return "BAYER_GRBG";
            case PixelFormat::BAYER_GBRG:
                return "BAYER_GBRG";
            case PixelFormat::BAYER_BGGR:
                return "BAYER_BGGR";
        }
        return "unknown";
    }

    std::string validate(const ImageView& image) {
        if (image.data == nullptr) {
            return "image: no pixel data";
        }
        if (image.width <= 0 || image.height <= 0) {
            return "image: size must be positive, got " + std::to_string(image.width) + "x" +
                   std::to_string(image.height);
        }
        if (is_bayer(image.format) && (image.width < 2 || image.height < 2)) {
            return std::string("image: ") + to_string(image.format) + " needs at least 2x2 pixels";
        }
        if (image.row_bytes() < image.width * bytes_per_pixel(image.format)) {
            return "image: stride " + std::to_string(image.stride) + " bytes is shorter than a row of " +
                   std::to_string(image.width * bytes_per_pixel(image.format)) + " bytes";
        }
        return {};
    }

    std::array<float, 3> sample_rgb(const ImageView& image, float x, float y) {
        // bilinear between the four pixel centres around (x, y), replicating the border
        const float u  = std::clamp(x - 0.5F, 0.0F, static_cast<float>(image.width - 1));
        const float v  = std::clamp(y - 0.5F, 0.0F, static_cast<float>(image.height - 1));
        const int x0   = static_cast<int>(u);
        const int y0   = static_cast<int>(v);
        const int x1   = std::min(x0 + 1, image.width - 1);
        const int y1   = std::min(y0 + 1, image.height - 1);
        const float fx = u - static_cast<float>(x0);
        const float fy = v - static_cast<float>(y0);
        const auto a   = pixel_rgb(image, x0, y0);
        const auto b   = pixel_rgb(image, x1, y0);
        const auto c   = pixel_rgb(image, x0, y1);
        const auto d   = pixel_rgb(image, x1, y1);
        std::array<float, 3> out{};
        for (int k = 0; k < 3; ++k) {
            const float top    = a[k] + fx * (b[k] - a[k]);
            const float bottom = c[k] + fx * (d[k] - c[k]);
            out[k]             = top + fy * (bottom - top);
        }
        return out;
    }

    void sample_rgb(const ImageView& image, std::span<const std::array<float, 2>> pixels, float* out, int out_stride) {
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            const auto rgb = sample_rgb(image, pixels[i][0], pixels[i][1]);
            float* row     = out + i * static_cast<std::size_t>(out_stride);
            row[0]         = rgb[0];
            row[1]         = rgb[1];
            row[2]         = rgb[2];
        }
    }

}  // namespace kestrel::visualmesh
