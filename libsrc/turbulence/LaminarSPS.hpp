// mSPH: laminar viscosity + sub-particle-scale (SPS) turbulence: Smagorinsky
// eddy viscosity with Yoshizawa's isotropic part (paper Eqs. 12-15, in the
// form of Dalrymple & Rogers 2006, Coastal Eng. 53:141-147, after Gotoh,
// Shibahara & Sakai 2001, as NUMERICS.md restores it):
//
//   S_ij = (d_j u_i + d_i u_j)/2,  |S| = sqrt(2 S_ij S_ij)
//   nu_t = (Cs Delta)^2 |S|
//   T_ij = tau_ij/rho = 2 nu_t (S_ij - S_kk delta_ij/3) - (2/3) CI Delta^2 |S|^2 delta_ij
//   du_a/dt += laminar term + sum_b m_b (T_a/rho_a + T_b/rho_b) . G_ab   (T = tau/rho)
//
// The paper's "-1/2" in S and its lost |S|^2 on the CI term are slips. The
// velocity gradient comes from the raw velocity u in every method; T = 0 on
// boundary particles. Delta is the initial particle spacing and CI = 0.00066
// (Blin et al. 2002), as the paper states (TrixiParticles.jl's Dalrymple model
// defaults to the same Cs and CI); DualSPHysics uses CI = 0.0066 and
// Delta = dx/sqrt(dim) instead.
//
//   constant/turbulenceProperties:
//     model             laminarSPS;
//     laminarSPSCoeffs  { nu 1e-6; Cs 0.12; CI 0.00066; }
#pragma once

#include "core/Dictionary.hpp"
#include "turbulence/LaminarViscosity.hpp"

namespace msph {

struct LaminarSPS {
    static constexpr const char* typeName = "laminarSPS";
    static constexpr bool needsStress = true;
    LaminarViscosity laminar{1e-6};
    double Cs = 0.12, CI = 0.00066, Delta = 0;

    LaminarSPS(const Dictionary& turbulence, double dx);
    LaminarSPS(double nu, double cs, double ci, double delta) : laminar(nu), Cs(cs), CI(ci), Delta(delta) {}

    double nu() const { return laminar.nu0; }

    //- nu_t = (Cs Delta)^2 |S|
    template <int dim>
    double eddyViscosity(const Tensor<dim>& gradU) const {
        const Tensor<dim> S = 0.5 * (gradU + gradU.transpose());
        return Cs * Cs * Delta * Delta * std::sqrt(2 * S.squaredNorm());
    }

    //- T = tau/rho from the velocity gradient gradU(i, j) = d u_i / d x_j.
    template <int dim>
    Tensor<dim> stress(const Tensor<dim>& gradU) const {
        const Tensor<dim> S = 0.5 * (gradU + gradU.transpose());
        const double S2 = 2 * S.squaredNorm();  // |S|^2
        const double nu_t = Cs * Cs * Delta * Delta * std::sqrt(S2);
        return 2 * nu_t * (S - (S.trace() / 3) * Tensor<dim>::Identity()) -
               ((2.0 / 3.0) * CI * Delta * Delta * S2) * Tensor<dim>::Identity();
    }

    template <int dim>
    MSPH_INLINE Vector<dim> acceleration(const PairTerms<dim>& t) const {
        // laminar + m_b T G_ab, the pass's T = (tau/rho)_a / rho_a + (tau/rho)_b / rho_b; written out
        // (Eigen's expression left out of line in the corrected pair loop: 13% of a 3D step)
        Vector<dim> acc = laminar.acceleration(t);
        for (int i = 0; i < dim; ++i) {
            double TG = 0;
            for (int j = 0; j < dim; ++j) TG += (*t.T)(i, j) * t.G_ab[j];
            acc[i] += t.m_b * TG;
        }
        return acc;
    }
};

}  // namespace msph
