// mSPH: laminar viscosity, Lo & Shao (2002) form (paper Eq. 15, with the dot
// product and eta^2 the paper lost restored):
//   du_a/dt += sum_b m_b [4 nu0 x_ab . G_ab / ((rho_a + rho_b)(r_ab^2 + eta^2))] u_ab
// Boundary particles enter with their velocity (zero when fixed): walls have
// friction.
//
//   constant/turbulenceProperties:
//     model          laminar;
//     laminarCoeffs  { nu 1e-6; }          // kinematic viscosity [m^2/s]
#pragma once

#include "core/Dictionary.hpp"
#include "turbulence/PairTerms.hpp"

namespace msph {

struct LaminarViscosity {
    static constexpr const char* typeName = "laminar";
    static constexpr bool needsStress = false;
    double nu0 = 1e-6;

    LaminarViscosity(const Dictionary& turbulence, double /*dx*/);
    explicit LaminarViscosity(double nu) : nu0(nu) {}
    double nu() const { return nu0; }

    template <int dim>
    MSPH_INLINE Vector<dim> acceleration(const PairTerms<dim>& t) const {
        return (t.m_b * 4 * nu0 * t.x_ab.dot(t.G_ab) * t.invRhoSum * t.invR2eta2) * t.u_ab;
    }
};

}  // namespace msph
