// mSPH: what a viscosity model sees of one pair (a, b) in the fused pass.
#pragma once

#include "particles/Vector.hpp"


namespace msph {

template <int dim>
using Tensor = Eigen::Matrix<double, dim, dim>;

//- A symmetric dim x dim tensor kept as its upper triangle, row by row (6 numbers in 3D, not 9):
//  the SPS stress, stored per particle by the corrected passes. full() and assignSum() read entry
//  (i, j) of the lower triangle as (j, i); the stress is formed from S = (grad u + grad u^T) / 2, whose
//  mirrored entries are the same sums, so the tensor they give is the one stored, bit for bit.
template <int dim>
struct SymmetricTensor {
    static constexpr int size = dim * (dim + 1) / 2;
    double v[size];

    static constexpr int index(int i, int j) {  // i <= j
        return i * dim - i * (i - 1) / 2 + (j - i);
    }
    static SymmetricTensor upper(const Tensor<dim>& T) {
        SymmetricTensor s;
        for (int i = 0; i < dim; ++i)
            for (int j = i; j < dim; ++j) s.v[index(i, j)] = T(i, j);
        return s;
    }
    double operator()(int i, int j) const { return v[i <= j ? index(i, j) : index(j, i)]; }
    Tensor<dim> full() const {
        Tensor<dim> T;
        for (int i = 0; i < dim; ++i)
            for (int j = 0; j < dim; ++j) T(i, j) = (*this)(i, j);
        return T;
    }
    //- x^T S x.
    MSPH_INLINE double quadratic(const Vector<dim>& x) const {
        double diagonal = 0, off = 0;
        for (int i = 0; i < dim; ++i) {
            diagonal += v[index(i, i)] * x[i] * x[i];
            for (int j = i + 1; j < dim; ++j) off += v[index(i, j)] * x[i] * x[j];
        }
        return diagonal + 2 * off;
    }
};

//- y = a + b with b held symmetric (assignSum's element-by-element sum, the same numbers).
template <int dim>
MSPH_INLINE inline void assignSum(Tensor<dim>& y, const Tensor<dim>& a, const SymmetricTensor<dim>& b) {
    for (int j = 0; j < dim; ++j)
        for (int i = 0; i < dim; ++i) y(i, j) = a(i, j) + b(i, j);
}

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
