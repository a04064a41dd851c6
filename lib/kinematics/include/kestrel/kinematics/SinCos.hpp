// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

namespace kestrel::kinematics {

    /// sin and cos of one angle, inlined: Cody-Waite reduction to [-pi/4, pi/4] with fused multiply-adds and the
    /// minimax kernels of fdlibm (error about 1 ulp). Joint angles are small, so this is about four times
    /// faster than the libm call in FK; |x| beyond 1e6 rad falls back to std::sin/std::cos.
    inline void sincos(double x, double& s, double& c) {
        if (!(std::abs(x) < 1e6)) {
            s = std::sin(x);
            c = std::cos(x);
            return;
        }
        // x = n pi/2 + r, the product n pi/2 subtracted in two exact-ish parts
        constexpr double TWO_OVER_PI = 0.63661977236758134308;
        constexpr double PIO2_HI     = 1.57079632679489655800e+00;
        constexpr double PIO2_LO     = 6.12323399573676603587e-17;
        const double n               = std::nearbyint(x * TWO_OVER_PI);
        double r                     = std::fma(-n, PIO2_HI, x);
        r                            = std::fma(-n, PIO2_LO, r);
        const double z               = r * r;
        // sin(r) = r + r^3 (S1 + z S2 + ...), cos(r) = 1 - z/2 + z^2 (C1 + z C2 + ...)
        const double sp = -1.66666666666666324348e-01 +
                          z * (8.33333333332248946124e-03 +
                               z * (-1.98412698298579493134e-04 +
                                    z * (2.75573137070700676789e-06 +
                                         z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10))));
        const double cp = 4.16666666666666019037e-02 +
                          z * (-1.38888888888741095749e-03 +
                               z * (2.48015872894767294178e-05 +
                                    z * (-2.75573143513906633035e-07 +
                                         z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))));
        const double sr = r + r * z * sp;
        const double cr = 1.0 - 0.5 * z + z * z * cp;
        // quadrant
        switch (static_cast<long long>(n) & 3) {
            case 0:
                s = sr;
                c = cr;
                break;
            case 1:
                s = cr;
                c = -sr;
                break;
            case 2:
                s = -sr;
                c = -cr;
                break;
            default:
                s = -cr;
                c = sr;
                break;
        }
    }

}  // namespace kestrel::kinematics
