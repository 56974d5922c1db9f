// mSPH: quintic spline (Morris et al. 1997), support 3h.
//   W = alpha_D [(3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5] (each term only while positive),
//   alpha_D = 7/(478 pi h^2) in 2D, 1/(120 pi h^3) in 3D.
//   system/msphSchemes:  kernel quinticSpline;
#pragma once

#include <algorithm>
#include <numbers>

namespace msph {

template <int dim>
struct QuinticSpline {
    static constexpr const char* typeName = "quinticSpline";
    static constexpr double support = 3.0;
    static constexpr double sigma = dim == 2 ? 7.0 / (478.0 * std::numbers::pi) : 1.0 / (120.0 * std::numbers::pi);

    // branch-free: each (k - q)_+ vanishes beyond k
    static double f(double q) {
        const double s3 = std::max(3 - q, 0.0), s2 = std::max(2 - q, 0.0), s1 = std::max(1 - q, 0.0);
        return p5(s3) - 6 * p5(s2) + 15 * p5(s1);
    }
    static double df(double q) {
        const double s3 = std::max(3 - q, 0.0), s2 = std::max(2 - q, 0.0), s1 = std::max(1 - q, 0.0);
        return -5 * p4(s3) + 30 * p4(s2) - 75 * p4(s1);
    }
    static double d2f(double q) {
        const double s3 = std::max(3 - q, 0.0), s2 = std::max(2 - q, 0.0), s1 = std::max(1 - q, 0.0);
        return 20 * s3 * s3 * s3 - 120 * s2 * s2 * s2 + 300 * s1 * s1 * s1;
    }

private:
    static double p4(double s) {
        const double s2 = s * s;
        return s2 * s2;
    }
    static double p5(double s) { return p4(s) * s; }
};

}  // namespace msph
