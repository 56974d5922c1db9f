// mSPH: Wendland C2 kernel (Wendland 1995), support 2h.
//   W = alpha_D (1 - q/2)^4 (2q + 1),  alpha_D = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.
//   system/msphSchemes:  kernel wendlandC2;
#pragma once

#include <algorithm>
#include <numbers>

namespace msph {

template <int dim>
struct WendlandC2 {
    static constexpr const char* typeName = "wendlandC2";
    static constexpr double support = 2.0;
    static constexpr double sigma = dim == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);

    // branch-free: (1 - q/2)_+ vanishes beyond the support
    static double f(double q) {
        const double s = std::max(1 - 0.5 * q, 0.0), s2 = s * s;
        return s2 * s2 * (2 * q + 1);
    }
    static double df(double q) {
        const double s = std::max(1 - 0.5 * q, 0.0);
        return -5 * q * s * s * s;
    }
    static double d2f(double q) {
        const double s = std::max(1 - 0.5 * q, 0.0);
        return s * s * (7.5 * q - 5 * s);
    }
};

}  // namespace msph
