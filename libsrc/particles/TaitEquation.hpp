// mSPH: Tait equation of state (paper Eq. 6, gamma = 7).
//   P = B [(rho/rho0)^7 - 1],  B = c0^2 rho0 / 7,  c = c0 (rho/rho0)^3
// Evaluated once per particle with multiplications: no pow in a pair loop.
#pragma once

#include <cmath>

namespace msph {

struct TaitEquation {
    double rho0 = 1000;
    double c0 = 0;
    double B = 0;

    TaitEquation() = default;
    TaitEquation(double rho0_, double c0_) : rho0(rho0_), c0(c0_), B(c0_ * c0_ * rho0_ / 7) {}

    double pressure(double rho) const {
        const double r = rho / rho0, r2 = r * r, r3 = r2 * r;
        return B * (r3 * r3 * r - 1);
    }
    double soundSpeed(double rho) const {
        const double r = rho / rho0;
        return c0 * r * r * r;
    }
    //- Internal energy per unit mass relative to rho0 [J/kg]:
    //  e(rho) = int_rho0^rho P / rho'^2 drho' = B [(r^6 - 1) / (6 rho0) + 1/rho - 1/rho0], r = rho/rho0
    //  (what the pressure's work on compression stores; d e / d rho = P / rho^2).
    double internalEnergy(double rho) const {
        const double r = rho / rho0, r2 = r * r, r6 = r2 * r2 * r2;
        return B * ((r6 - 1) / (6 * rho0) + 1 / rho - 1 / rho0);
    }
    //- The inverse: the density at pressure p.
    double density(double p) const { return rho0 * std::pow(1 + p / B, 1.0 / 7.0); }
};

}  // namespace msph
