// mSPH: quintic spline (Morris et al. 1997), support 3h.
//   W = alpha_D [(3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5] (each term only while positive),
//   alpha_D = 7/(478 pi h^2) in 2D, 1/(120 pi h^3) in 3D.
//   system/msphSchemes:  kernel quinticSpline;
#pragma once

#include <numbers>

namespace msph {

template <int dim>
struct QuinticSpline {
    static constexpr const char* typeName = "quinticSpline";
    static constexpr double support = 3.0;
    static constexpr double sigma = dim == 2 ? 7.0 / (478.0 * std::numbers::pi) : 1.0 / (120.0 * std::numbers::pi);

    static double f(double q) {
        double w = 0;
        if (q < 3) { const double s = 3 - q, s2 = s * s; w += s2 * s2 * s; }
        if (q < 2) { const double s = 2 - q, s2 = s * s; w -= 6 * s2 * s2 * s; }
        if (q < 1) { const double s = 1 - q, s2 = s * s; w += 15 * s2 * s2 * s; }
        return w;
    }
    static double df(double q) {
        double w = 0;
        if (q < 3) { const double s = 3 - q, s2 = s * s; w -= 5 * s2 * s2; }
        if (q < 2) { const double s = 2 - q, s2 = s * s; w += 30 * s2 * s2; }
        if (q < 1) { const double s = 1 - q, s2 = s * s; w -= 75 * s2 * s2; }
        return w;
    }
};

}  // namespace msph
