// mSPH: Monaghan's cubic B-spline (paper Eq. 5), support 2h.
//   W = alpha_D { 1 - 3/2 q^2 + 3/4 q^3  (q < 1);  (2 - q)^3 / 4  (q < 2) }
//   alpha_D = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D (the paper's 3D constant is a slip).
//   system/msphSchemes:  kernel cubicSpline;
#pragma once

#include <numbers>

namespace msph {

template <int dim>
struct CubicSpline {
    static constexpr const char* typeName = "cubicSpline";
    static constexpr double support = 2.0;
    static constexpr double sigma = dim == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi;

    //- W h^dim / sigma
    static double f(double q) {
        if (q < 1) return 1 - 1.5 * q * q + 0.75 * q * q * q;
        if (q < 2) {
            const double s = 2 - q;
            return 0.25 * s * s * s;
        }
        return 0;
    }
    //- d f / d q
    static double df(double q) {
        if (q < 1) return -3 * q + 2.25 * q * q;
        if (q < 2) {
            const double s = 2 - q;
            return -0.75 * s * s;
        }
        return 0;
    }
};

}  // namespace msph
