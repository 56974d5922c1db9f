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

#include <cmath>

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

    //- laminar + m_b T G_ab, the pass's T = (tau/rho)_a / rho_a + (tau/rho)_b / rho_b. Written out: GCC
    //  left Eigen's expression out of line in the corrected pair loops, a call per pair (13% of a 3D
    //  mSPH-T-K step once), and the build test pairLoopsInlined.sh fails on such calls. The products
    //  and fused multiply-adds are those of that compiled expression, in its order, to keep the
    //  rounding near what it was: the impact peaks of a dam break move with any rounding (README,
    //  Speed: a plain loop here moved one of them from +73% to +350%).
    template <int dim>
    MSPH_INLINE Vector<dim> acceleration(const PairTerms<dim>& t) const {
        const Tensor<dim>& T = *t.T;
        const Vector<dim>& G = t.G_ab;
        const double m = t.m_b;
        Vector<dim> acc = laminar.acceleration(t);
        const auto row = [&](int i) { return std::fma(m * T(i, 1), G[1], (m * T(i, 0)) * G[0]); };
        if constexpr (dim == 2) {
            for (int i = 0; i < 2; ++i) acc[i] += row(i);
        } else {
            for (int i = 0; i < 2; ++i) acc[i] += std::fma(m * T(i, 2), G[2], row(i));
            acc[2] += std::fma(m * T(2, 0), G[0], std::fma(m * T(2, 2), G[2], (m * T(2, 1)) * G[1]));
        }
        return acc;
    }
};

}  // namespace msph
