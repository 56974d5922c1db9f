// mSPH: the completeness (moment-matrix) correction of kernel and gradient
// (paper Eqs. 16, 18, 19, in the corrected form of NUMERICS.md).
//
//   p_ab = [1, (x_b - x_a)/h]                  (h-scaled: A stays well conditioned)
//   A_a  = sum_b V_b W_ab p_ab p_ab^T          (self term included, b all)
//   C_a  = A_a^-1
//   W^m_ab        = W_ab (C_a p_ab)_0
//   grad_a W^m_ab = W_ab (C_a p_ab)_{1..d} / h
//
// W^m reproduces constant and linear fields exactly and the gradient row
// the gradient of a linear field. Where the reciprocal condition number of A
// is below 1e-3 (an isolated particle, a thin jet) the particle falls back to
// the Shepard kernel W^S = W / sum_b V_b W with the plain gradient; C then
// holds e0 e0^T / A_00, so W^m = W^S either way and only the gradient branches.
#pragma once

#include "particles/Vector.hpp"

#include <Eigen/Dense>

namespace msph {

template <int dim>
using MomentMatrix = Eigen::Matrix<double, dim + 1, dim + 1>;

template <int dim>
using MomentVector = Eigen::Matrix<double, dim + 1, 1>;

//- p_ab from x_ab = x_a - x_b.
template <int dim>
inline MomentVector<dim> momentVector(const Vector<dim>& x_ab, double invh) {
    MomentVector<dim> p;
    p[0] = 1;
    p.template tail<dim>() = -x_ab * invh;
    return p;
}

//- C = A^-1, or the Shepard fallback where the reciprocal condition number
//  of A is below minRcond; returns true when corrected.
template <int dim>
inline bool invertMoments(const MomentMatrix<dim>& A, MomentMatrix<dim>& C, double minRcond) {
    Eigen::SelfAdjointEigenSolver<MomentMatrix<dim>> eig;
    if constexpr (dim == 2) eig.computeDirect(A, Eigen::EigenvaluesOnly);
    else eig.compute(A, Eigen::EigenvaluesOnly);
    const auto& lambda = eig.eigenvalues();  // ascending
    if (eig.info() == Eigen::Success && lambda[dim] > 0 && lambda[0] >= minRcond * lambda[dim]) {
        C = A.ldlt().solve(MomentMatrix<dim>::Identity());
        return true;
    }
    C.setZero();
    C(0, 0) = A(0, 0) > 0 ? 1 / A(0, 0) : 0;
    return false;
}

}  // namespace msph
