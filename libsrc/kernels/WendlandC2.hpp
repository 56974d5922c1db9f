// mSPH: Wendland C2 kernel (Wendland 1995), support 2h.
//   W = alpha_D (1 - q/2)^4 (2q + 1),  alpha_D = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.
//   system/msphSchemes:  kernel wendlandC2;
#pragma once

#include <numbers>

namespace msph {

template <int dim>
struct WendlandC2 {
    static constexpr const char* typeName = "wendlandC2";
    static constexpr double support = 2.0;
    static constexpr double sigma = dim == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);

    static double f(double q) {
        if (q >= 2) return 0;
        const double s = 1 - 0.5 * q, s2 = s * s;
        return s2 * s2 * (2 * q + 1);
    }
    static double df(double q) {
        if (q >= 2) return 0;
        const double s = 1 - 0.5 * q;
        return -5 * q * s * s * s;
    }
};

}  // namespace msph
