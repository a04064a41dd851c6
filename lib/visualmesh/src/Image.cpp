// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Image.hpp"

#include <algorithm>
#include <cmath>

namespace kestrel::visualmesh {

    namespace {

        constexpr float INV_255 = 1.0F / 255.0F;

        // an 8-bit sample as a value in [0, 1]
        float unit(uint8_t v) {
            return static_cast<float>(v) * INV_255;
        }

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
                    const uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * 3;
                    return {unit(p[0]), unit(p[1]), unit(p[2])};
                }
                case PixelFormat::RGBA: {
                    const uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * 4;
                    return {unit(p[0]), unit(p[1]), unit(p[2])};
                }
                case PixelFormat::BGR: {
                    const uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * 3;
                    return {unit(p[2]), unit(p[1]), unit(p[0])};
                }
                case PixelFormat::BGRA: {
                    const uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * 4;
                    return {unit(p[2]), unit(p[1]), unit(p[0])};
                }
                case PixelFormat::GREY: {
                    const float v = unit(row[x]);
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
                        sum[c] += static_cast<float>(r[xx]);
                        ++count[c];
                    }
                }
            }
            std::array<float, 3> out{};
            for (int c = 0; c < 3; ++c) {
                out[c] = c == own ? unit(row[x]) : sum[c] / static_cast<float>(count[c]) * INV_255;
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

    namespace {

        // bilinear weights and the four pixel corners around (x, y), border replicated
        struct Corners {
            int x0, y0, x1, y1;
            float fx, fy;
        };

        Corners corners(const ImageView& image, float x, float y) {
            const float u = std::clamp(x - 0.5F, 0.0F, static_cast<float>(image.width - 1));
            const float v = std::clamp(y - 0.5F, 0.0F, static_cast<float>(image.height - 1));
            Corners c{};
            c.x0 = static_cast<int>(u);
            c.y0 = static_cast<int>(v);
            c.x1 = std::min(c.x0 + 1, image.width - 1);
            c.y1 = std::min(c.y0 + 1, image.height - 1);
            c.fx = u - static_cast<float>(c.x0);
            c.fy = v - static_cast<float>(c.y0);
            return c;
        }

        std::array<float, 3> blend(const std::array<float, 3>& a,
                                   const std::array<float, 3>& b,
                                   const std::array<float, 3>& c,
                                   const std::array<float, 3>& d,
                                   float fx,
                                   float fy) {
            std::array<float, 3> out{};
            for (int k = 0; k < 3; ++k) {
                const float top    = a[k] + fx * (b[k] - a[k]);
                const float bottom = c[k] + fx * (d[k] - c[k]);
                out[k]             = top + fy * (bottom - top);
            }
            return out;
        }

        // interleaved 8-bit formats: the channel order and pixel size are compile-time, so the four corner reads
        // are plain loads
        template <int BPP, int R, int G, int B>
        void sample_interleaved(const ImageView& image,
                                std::span<const std::array<float, 2>> pixels,
                                float* out,
                                int out_stride) {
            const std::ptrdiff_t row = image.row_bytes();
            for (std::size_t i = 0; i < pixels.size(); ++i) {
                const Corners c  = corners(image, pixels[i][0], pixels[i][1]);
                const uint8_t* a = image.data + c.y0 * row + static_cast<std::ptrdiff_t>(c.x0) * BPP;
                const uint8_t* b = image.data + c.y0 * row + static_cast<std::ptrdiff_t>(c.x1) * BPP;
                const uint8_t* d = image.data + c.y1 * row + static_cast<std::ptrdiff_t>(c.x0) * BPP;
                const uint8_t* e = image.data + c.y1 * row + static_cast<std::ptrdiff_t>(c.x1) * BPP;
                const auto rgb   = [](const uint8_t* p) {
                    return std::array<float, 3>{unit(p[R]), unit(p[G]), unit(p[B])};
                };
                const auto v = blend(rgb(a), rgb(b), rgb(d), rgb(e), c.fx, c.fy);
                float* o     = out + i * static_cast<std::size_t>(out_stride);
                o[0]         = v[0];
                o[1]         = v[1];
                o[2]         = v[2];
            }
        }

    }  // namespace

    std::array<float, 3> sample_rgb(const ImageView& image, float x, float y) {
        // bilinear between the four pixel centres around (x, y), replicating the border
        const Corners c = corners(image, x, y);
        return blend(pixel_rgb(image, c.x0, c.y0),
                     pixel_rgb(image, c.x1, c.y0),
                     pixel_rgb(image, c.x0, c.y1),
                     pixel_rgb(image, c.x1, c.y1),
                     c.fx,
                     c.fy);
    }

    void sample_rgb(const ImageView& image, std::span<const std::array<float, 2>> pixels, float* out, int out_stride) {
        switch (image.format) {
            case PixelFormat::RGB:
                sample_interleaved<3, 0, 1, 2>(image, pixels, out, out_stride);
                return;
            case PixelFormat::RGBA:
                sample_interleaved<4, 0, 1, 2>(image, pixels, out, out_stride);
                return;
            case PixelFormat::BGR:
                sample_interleaved<3, 2, 1, 0>(image, pixels, out, out_stride);
                return;
            case PixelFormat::BGRA:
                sample_interleaved<4, 2, 1, 0>(image, pixels, out, out_stride);
                return;
            case PixelFormat::GREY:
                sample_interleaved<1, 0, 0, 0>(image, pixels, out, out_stride);
                return;
            default:
                break;
        }
        // Bayer: demosaic each corner
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            const auto rgb = sample_rgb(image, pixels[i][0], pixels[i][1]);
            float* row     = out + i * static_cast<std::size_t>(out_stride);
            row[0]         = rgb[0];
            row[1]         = rgb[1];
            row[2]         = rgb[2];
        }
    }

}  // namespace kestrel::visualmesh
