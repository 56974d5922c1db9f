// mSPH: Monaghan's cubic B-spline (paper Eq. 5), support 2h.
//   W = alpha_D { 1 - 3/2 q^2 + 3/4 q^3  (q < 1);  (2 - q)^3 / 4  (q < 2) }
//   alpha_D = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D (the paper's 3D constant is a slip).
//   system/msphSchemes:  kernel cubicSpline;
#pragma once

#include <algorithm>
#include <numbers>

namespace msph {

template <int dim>
struct CubicSpline {
    static constexpr const char* typeName = "cubicSpline";
    static constexpr double support = 2.0;
    static constexpr double sigma = dim == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi;

    //- W h^dim / sigma, branch-free: (2 - q)_+^3 / 4 - (1 - q)_+^3, which is
    //  1 - 3/2 q^2 + 3/4 q^3 for q < 1
    static double f(double q) {
        const double s = std::max(2 - q, 0.0), t = std::max(1 - q, 0.0);
        return 0.25 * s * s * s - t * t * t;
    }
    //- d f / d q = -3/4 (2 - q)_+^2 + 3 (1 - q)_+^2
    static double df(double q) {
        const double s = std::max(2 - q, 0.0), t = std::max(1 - q, 0.0);
        return 3 * t * t - 0.75 * s * s;
    }
    //- d2 f / d q2 = 3/2 (2 - q)_+ - 6 (1 - q)_+
    static double d2f(double q) {
        const double s = std::max(2 - q, 0.0), t = std::max(1 - q, 0.0);
        return 1.5 * s - 6 * t;
    }
};

}  // namespace msph
