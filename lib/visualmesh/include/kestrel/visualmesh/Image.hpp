// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// Camera images as the engines read them, and the one input sampler both engines share: RGB in [0, 1], sampled
/// bilinearly at continuous pixel coordinates (Lens.hpp convention: pixel (i, j) has its centre at (i + 0.5,
/// j + 0.5)); the border is replicated. Bayer images are demosaiced bilinearly (3x3 same-colour mean, mirrored at
/// the border) at each of the four bilinear corners. Greyscale gives R = G = B; alpha is ignored.

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace kestrel::visualmesh {

    /// Byte layouts of 8-bit images.
    enum class PixelFormat {
        RGB,
        RGBA,
        BGR,
        BGRA,
        GREY,
        BAYER_RGGB,  ///< row 0: R G R G ..., row 1: G B G B ...
        BAYER_GRBG,  ///< row 0: G R ..., row 1: B G ...
        BAYER_GBRG,  ///< row 0: G B ..., row 1: R G ...
        BAYER_BGGR,  ///< row 0: B G ..., row 1: G R ...
    };

    /// Bytes per pixel of a format (1 for greyscale and Bayer).
    int bytes_per_pixel(PixelFormat format);
    /// Name of a format, e.g. "BAYER_RGGB".
    const char* to_string(PixelFormat format);

    /// A non-owning view of an 8-bit image.
    struct ImageView {
        const uint8_t* data = nullptr;
        int width           = 0;  ///< px
        int height          = 0;  ///< px
        int stride          = 0;  ///< bytes per row; 0 means width * bytes_per_pixel(format)
        PixelFormat format  = PixelFormat::RGB;

        [[nodiscard]] int row_bytes() const { return stride != 0 ? stride : width * bytes_per_pixel(format); }
    };

    /// Empty when the view is usable, otherwise what is wrong.
    std::string validate(const ImageView& image);

    /// RGB in [0, 1] at continuous pixel coordinates (px).
    std::array<float, 3> sample_rgb(const ImageView& image, float x, float y);

    /// Samples every pixel coordinate into rows of out (row i at out + i * out_stride, 3 floats each).
    void sample_rgb(const ImageView& image, std::span<const std::array<float, 2>> pixels, float* out, int out_stride);

}  // namespace kestrel::visualmesh
