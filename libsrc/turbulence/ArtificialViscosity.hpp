// mSPH: Monaghan's artificial viscosity (paper Eq. 7).
//   Pi_ab = -alpha c_ab mu_ab / rho_ab  when u_ab . x_ab < 0, else 0
//   mu_ab = h u_ab . x_ab / (r_ab^2 + eta^2),  c_ab, rho_ab the pair means
// and the momentum equation gains  -sum_b m_b Pi_ab grad_a W_ab.
//
//   constant/turbulenceProperties:
//     model             artificial;
//     artificialCoeffs  { alpha 0.08; }     // the paper's 2D dam break
#pragma once

#include "core/Dictionary.hpp"
#include "particles/SphModels.hpp"

namespace msph {

struct ArtificialViscosity {
    static constexpr const char* typeName = "artificial";
    double alpha = 0.08;

    template <int dim>
    ArtificialViscosity(const Dictionary& turbulence, const SphSettings<dim>&) {
        const Dictionary& coeffs = turbulence.subDictOrEmpty("artificialCoeffs");
        coeffs.checkKeys({"alpha"});
        alpha = coeffs.getPositiveOrDefault("alpha", 0.08, true);
    }

    //- The viscous acceleration of a due to b.
    template <int dim>
    Vector<dim> acceleration(double m_b, double rho_a, double rho_b, double c_a, double c_b, double ux_ab,
                             double r2, double h, double eta2, const Vector<dim>& gradW_ab) const {
        if (ux_ab >= 0) return Vector<dim>::Zero();
        const double mu_ab = h * ux_ab / (r2 + eta2);
        const double Pi_ab = -alpha * 0.5 * (c_a + c_b) * mu_ab / (0.5 * (rho_a + rho_b));
        return -m_b * Pi_ab * gradW_ab;
    }
};

}  // namespace msph
