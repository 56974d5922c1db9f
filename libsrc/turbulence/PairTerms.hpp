// mSPH: what a viscosity model sees of one pair (a, b) in the fused pass.
#pragma once

#include "particles/Vector.hpp"


namespace msph {

template <int dim>
using Tensor = Eigen::Matrix<double, dim, dim>;

template <int dim>
struct PairTerms {
    double m_b, c_a, c_b;
    double invRhoSum;           // 1 / (rho_a + rho_b)
    double invR2eta2;           // 1 / (|x_ab|^2 + eta^2)
    double h;
    Vector<dim> x_ab, u_ab;     // u: the velocity the method uses (U in mSPH-T-K)
    Vector<dim> G_ab;           // grad_a W_ab, or its corrected form
    const Tensor<dim>* T;       // T_a + T_b, the SPS stresses tau / rho^2 of both (only for models with stress)
};
// Reciprocals are taken once per pair (or per particle) by the pass: a
// division costs several multiplications, and every model needs the same ones.

}  // namespace msph
