// mSPH: Monaghan's artificial viscosity (paper Eq. 7).
//   Pi_ab = -alpha c_ab mu_ab / rho_ab  when u_ab . x_ab < 0, else 0
//   mu_ab = h u_ab . x_ab / (r_ab^2 + eta^2),  c_ab, rho_ab the pair means
// and the momentum equation gains  -sum_b m_b Pi_ab G_ab.
//
//   constant/turbulenceProperties:
//     model             artificial;
//     artificialCoeffs  { alpha 0.08; }     // the paper's 2D dam break
#pragma once

#include "core/Dictionary.hpp"
#include "turbulence/PairTerms.hpp"

namespace msph {

struct ArtificialViscosity {
    static constexpr const char* typeName = "artificial";
    static constexpr bool needsStress = false;
    double alpha = 0.08;

    ArtificialViscosity(const Dictionary& turbulence, double /*dx*/);

    //- Its damping is bounded by the CFL condition's sigma term, not a viscous bound.
    double nu() const { return 0; }

    template <int dim>
    MSPH_INLINE Vector<dim> acceleration(const PairTerms<dim>& t) const {
        const double ux_ab = t.u_ab.dot(t.x_ab);
        if (ux_ab >= 0) return Vector<dim>::Zero();
        const double mu_ab = t.h * ux_ab * t.invR2eta2;
        const double Pi_ab = -alpha * (t.c_a + t.c_b) * mu_ab * t.invRhoSum;  // c_ab / rho_ab = (c_a + c_b) / (rho_a + rho_b)
        return -t.m_b * Pi_ab * t.G_ab;
    }
};

}  // namespace msph
