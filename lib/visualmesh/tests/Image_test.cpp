// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Image.hpp"

#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace kestrel::visualmesh {
    namespace {

        // an image of the given format whose every pixel has colour rgb (a Bayer mosaic of it for Bayer formats)
        std::vector<uint8_t> encode(PixelFormat f,
                                    int w,
                                    int h,
                                    const std::function<std::array<uint8_t, 3>(int, int)>& rgb) {
            const int bpp = bytes_per_pixel(f);
            std::vector<uint8_t> out(static_cast<std::size_t>(w) * h * bpp);
            for (int y = 0; y < h; ++y) {
                for (int x = 0; x < w; ++x) {
                    const auto c = rgb(x, y);
                    uint8_t* p   = &out[(static_cast<std::size_t>(y) * w + x) * bpp];
                    switch (f) {
                        case PixelFormat::RGB:
                            p[0] = c[0], p[1] = c[1], p[2] = c[2];
                            break;
                        case PixelFormat::RGBA:
                            p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 7;
                            break;
                        case PixelFormat::BGR:
                            p[0] = c[2], p[1] = c[1], p[2] = c[0];
                            break;
                        case PixelFormat::BGRA:
                            p[0] = c[2], p[1] = c[1], p[2] = c[0], p[3] = 7;
                            break;
                        case PixelFormat::GREY:
                            p[0] = c[1];
                            break;
                        default: {
                            // colour of the photosite from the pattern's 2x2 cell
                            static constexpr int CELL[4][4] = {{0, 1, 1, 2}, {1, 0, 2, 1}, {1, 2, 0, 1}, {2, 1, 1, 0}};
                            const int pattern = static_cast<int>(f) - static_cast<int>(PixelFormat::BAYER_RGGB);
                            p[0]              = c[CELL[pattern][(y & 1) * 2 + (x & 1)]];
                        }
                    }
                }
            }
            return out;
        }

        const PixelFormat ALL[] = {PixelFormat::RGB,
                                   PixelFormat::RGBA,
                                   PixelFormat::BGR,
                                   PixelFormat::BGRA,
                                   PixelFormat::GREY,
                                   PixelFormat::BAYER_RGGB,
                                   PixelFormat::BAYER_GRBG,
                                   PixelFormat::BAYER_GBRG,
                                   PixelFormat::BAYER_BGGR};

        TEST(Image, ConstantColourDecodesToItselfEverywhereInEveryFormat) {
            const std::array<uint8_t, 3> colour{200, 90, 30};
            std::mt19937 rng(5);
            std::uniform_real_distribution<float> ux(-3.0F, 67.0F);
            std::uniform_real_distribution<float> uy(-3.0F, 51.0F);
            for (PixelFormat f : ALL) {
                const auto data = encode(f, 64, 48, [&](int, int) { return colour; });
                const ImageView im{data.data(), 64, 48, 0, f};
                ASSERT_EQ(validate(im), "");
                const bool grey = f == PixelFormat::GREY;
                for (int i = 0; i < 2000; ++i) {
                    const auto rgb = sample_rgb(im, ux(rng), uy(rng));
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_NEAR(rgb[c], (grey ? colour[1] : colour[c]) / 255.0F, 1e-6F) << to_string(f);
                    }
                }
            }
        }

        TEST(Image, BatchSamplerEqualsPointSamplerInEveryFormat) {
            std::mt19937 rng(8);
            std::uniform_int_distribution<int> byte(0, 255);
            std::uniform_real_distribution<float> ux(-2.0F, 35.0F);
            std::vector<std::array<float, 2>> where(500);
            for (auto& w : where) {
                w = {ux(rng), ux(rng) * 0.7F};
            }
            for (PixelFormat f : ALL) {
                const auto data = encode(f, 33, 23, [&](int, int) {
                    return std::array<uint8_t, 3>{static_cast<uint8_t>(byte(rng)),
                                                  static_cast<uint8_t>(byte(rng)),
                                                  static_cast<uint8_t>(byte(rng))};
                });
                const ImageView im{data.data(), 33, 23, 0, f};
                std::vector<float> out(where.size() * 4, 7.0F);
                sample_rgb(im, where, out.data(), 4);
                for (std::size_t i = 0; i < where.size(); ++i) {
                    const auto one = sample_rgb(im, where[i][0], where[i][1]);
                    for (int c = 0; c < 3; ++c) {
                        ASSERT_EQ(out[i * 4 + c], one[c]) << to_string(f);
                    }
                    ASSERT_EQ(out[i * 4 + 3], 7.0F);  // the padding float is left alone
                }
            }
        }

        TEST(Image, BilinearSamplingBetweenPixelCentres) {
            // red = 2x, green = 3y, blue = 100: pixel (i, j) has its centre at (i + 0.5, j + 0.5)
            const auto data = encode(PixelFormat::RGB, 40, 30, [](int x, int y) {
                return std::array<uint8_t, 3>{static_cast<uint8_t>(2 * x), static_cast<uint8_t>(3 * y), 100};
            });
            const ImageView im{data.data(), 40, 30, 0, PixelFormat::RGB};
            auto at = sample_rgb(im, 10.5F, 7.5F);
            EXPECT_FLOAT_EQ(at[0] * 255.0F, 20.0F);
            EXPECT_FLOAT_EQ(at[1] * 255.0F, 21.0F);
            at = sample_rgb(im, 11.25F, 8.0F);
            EXPECT_NEAR(at[0] * 255.0F, 21.5F, 1e-4F);
            EXPECT_NEAR(at[1] * 255.0F, 22.5F, 1e-4F);
            EXPECT_NEAR(at[2] * 255.0F, 100.0F, 1e-4F);
            // the border is replicated
            at = sample_rgb(im, 0.1F, 29.9F);
            EXPECT_NEAR(at[0] * 255.0F, 0.0F, 1e-4F);
            EXPECT_NEAR(at[1] * 255.0F, 87.0F, 1e-4F);
        }

        TEST(Image, BayerDemosaicIsExactOnLinearGradientsInside) {
            // bilinear demosaicing reproduces a linear field exactly away from the border
            for (PixelFormat f :
                 {PixelFormat::BAYER_RGGB, PixelFormat::BAYER_GRBG, PixelFormat::BAYER_GBRG, PixelFormat::BAYER_BGGR}) {
                const auto data = encode(f, 32, 32, [](int x, int y) {
                    return std::array<uint8_t, 3>{static_cast<uint8_t>(4 * x),
                                                  static_cast<uint8_t>(2 * y + 3 * x),
                                                  static_cast<uint8_t>(200 - 4 * y)};
                });
                const ImageView im{data.data(), 32, 32, 0, f};
                for (int y = 2; y < 30; ++y) {
                    for (int x = 2; x < 30; ++x) {
                        const auto rgb = sample_rgb(im, x + 0.5F, y + 0.5F);
                        EXPECT_NEAR(rgb[0] * 255.0F, 4.0F * x, 1e-3F) << to_string(f);
                        EXPECT_NEAR(rgb[1] * 255.0F, 2.0F * y + 3.0F * x, 1e-3F) << to_string(f);
                        EXPECT_NEAR(rgb[2] * 255.0F, 200.0F - 4.0F * y, 1e-3F) << to_string(f);
                    }
                }
            }
        }

        TEST(Image, ChannelOrderAndStride) {
            // a padded stride and BGR order give the same samples as tight RGB
            const auto rgb = encode(PixelFormat::RGB, 8, 4, [](int x, int y) {
                return std::array<uint8_t, 3>{static_cast<uint8_t>(10 * x), static_cast<uint8_t>(20 * y), 5};
            });
            const auto bgr = encode(PixelFormat::BGR, 8, 4, [](int x, int y) {
                return std::array<uint8_t, 3>{static_cast<uint8_t>(10 * x), static_cast<uint8_t>(20 * y), 5};
            });
            std::vector<uint8_t> padded(4 * 32, 0);
            for (int y = 0; y < 4; ++y) {
                std::copy_n(&bgr[y * 24], 24, &padded[y * 32]);
            }
            const ImageView a{rgb.data(), 8, 4, 0, PixelFormat::RGB};
            const ImageView b{padded.data(), 8, 4, 32, PixelFormat::BGR};
            for (float x : {0.2F, 3.3F, 7.9F}) {
                for (float y : {0.0F, 1.7F, 3.99F}) {
                    EXPECT_EQ(sample_rgb(a, x, y), sample_rgb(b, x, y));
                }
            }
        }

        TEST(Image, ValidateNamesTheProblem) {
            const uint8_t pixel[4] = {0, 0, 0, 0};
            EXPECT_NE(validate(ImageView{nullptr, 4, 4, 0, PixelFormat::RGB}).find("no pixel data"), std::string::npos);
            EXPECT_NE(validate(ImageView{pixel, 0, 4, 0, PixelFormat::RGB}).find("size"), std::string::npos);
            EXPECT_NE(validate(ImageView{pixel, 1, 1, 0, PixelFormat::BAYER_RGGB}).find("2x2"), std::string::npos);
            EXPECT_NE(validate(ImageView{pixel, 4, 1, 5, PixelFormat::RGB}).find("stride"), std::string::npos);
        }

    }  // namespace
}  // namespace kestrel::visualmesh
