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

#include <cmath>
#include <utility>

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

//- A symmetric (d+1) x (d+1) matrix stored as its upper triangle, row by
//  row: the moment matrices A_a and their inverses C_a (10 numbers in 3D, not 16).
template <int dim>
struct SymmetricMoments {
    static constexpr int n = dim + 1, size = n * (n + 1) / 2;
    Eigen::Matrix<double, size, 1> v = Eigen::Matrix<double, size, 1>::Zero();

    //- Upper-triangle index of (i, j), i <= j.
    static constexpr int index(int i, int j) { return i * n - i * (i - 1) / 2 + (j - i); }
    double operator()(int i, int j) const { return i <= j ? v[index(i, j)] : v[index(j, i)]; }

    //- A += w p p^T
    void addOuter(double w, const MomentVector<dim>& p) {
        int k = 0;
        for (int i = 0; i < n; ++i) {
            const double wp = w * p[i];
            for (int j = i; j < n; ++j) v[k++] += wp * p[j];
        }
    }
    //- C p
    MomentVector<dim> times(const MomentVector<dim>& p) const {
        MomentVector<dim> y;
        for (int i = 0; i < n; ++i) {
            double s = 0;
            for (int j = 0; j < n; ++j) s += (*this)(i, j) * p[j];
            y[i] = s;
        }
        return y;
    }
    //- Rows 1..d of C p for p = [1, y] (the corrected gradient's part), from y alone: p is not
    //  assembled (in memory it stalled the pair loop as it did the gather, MomentSums).
    MSPH_INLINE Vector<dim> timesTail(const Vector<dim>& y) const {
        Vector<dim> r;
        for (int i = 1; i < n; ++i) {
            double s = (*this)(i, 0);
            for (int j = 1; j < n; ++j) s += (*this)(i, j) * y[j - 1];
            r[i - 1] = s;
        }
        return r;
    }
    //- The first column (= row): C e0.
    MomentVector<dim> col0() const { return v.template head<n>(); }
    MomentMatrix<dim> full() const {
        MomentMatrix<dim> M;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) M(i, j) = (*this)(i, j);
        return M;
    }
    void setFull(const MomentMatrix<dim>& M) {
        for (int i = 0; i < n; ++i)
            for (int j = i; j < n; ++j) v[index(i, j)] = 0.5 * (M(i, j) + M(j, i));
    }
};

//- The correction gather's sums for one particle a, over its neighbours b:
//    A_a = sum w_b p p^T,  N_a = sum w_b p u_ba^T,  M_a = sum w'_b p u_ba^T
//  held as columns of four doubles (GCC's vector extension, also Clang's), so
//  that p and the 4 + 3 + 3 columns (3D) stay in registers: built through
//  Eigen's fixed-size types, p was assembled in memory piece by piece and read
//  back whole at every pair (a store-forwarding stall, 30% of the gather's
//  samples). The same sums as Eigen's outer products to rounding (unit test
//  CompletenessCorrection.RegisterSumsMatchEigen*). In 2D the fourth lane is unused.
template <int dim>
struct MomentSums {
    static_assert(dim == 2 || dim == 3);
    using Column = double __attribute__((vector_size(4 * sizeof(double))));
    Column A[dim + 1] = {}, N[dim] = {}, M[dim] = {};

    //- f(j) for j = 0 .. n-1 with j a constant: every access to the columns has a constant
    //  index, so that the compiler keeps them in registers (a loop left them in memory).
    template <int n, class F>
    MSPH_INLINE static void unrolled(F&& f) {
        [&]<int... j>(std::integer_sequence<int, j...>) MSPH_INLINE { (f(std::integral_constant<int, j>{}), ...); }(
            std::make_integer_sequence<int, n>{});
    }

    //- p_ab from x_ab = x_a - x_b, as momentVector().
    MSPH_INLINE static Column moment(const Vector<dim>& x_ab, double invh) {
        if constexpr (dim == 3) return Column{1, -x_ab[0] * invh, -x_ab[1] * invh, -x_ab[2] * invh};
        else return Column{1, -x_ab[0] * invh, -x_ab[1] * invh, 0};
    }
    //- A += (w p) p^T, with wp = w p formed once by the caller for A and N
    MSPH_INLINE void addMoments(const Column& wp, const Column& p) {
        unrolled<dim + 1>([&](auto j) MSPH_INLINE { A[j()] += wp * p[j()]; });
    }
    //- S += (w p) u^T, S = N or M
    MSPH_INLINE static void addFlux(Column (&S)[dim], const Column& wp, const Vector<dim>& u) {
        unrolled<dim>([&](auto j) MSPH_INLINE { S[j()] += wp * u[j()]; });
    }

    SymmetricMoments<dim> moments() const {
        SymmetricMoments<dim> S;
        unrolled<dim + 1>([&](auto j) MSPH_INLINE {
            unrolled<j() + 1>([&](auto i) MSPH_INLINE { S.v[SymmetricMoments<dim>::index(i(), j())] = A[j()][i()]; });
        });
        return S;
    }
    static Eigen::Matrix<double, dim + 1, dim> matrix(const Column (&S)[dim]) {
        Eigen::Matrix<double, dim + 1, dim> X;
        unrolled<dim>([&](auto j) MSPH_INLINE {
            unrolled<dim + 1>([&](auto i) MSPH_INLINE { X(i(), j()) = S[j()][i()]; });
        });
        return X;
    }
};

//- Whether the reciprocal condition number lambda_min / lambda_max of the
//  symmetric A is at least minRcond, by its eigenvalues.
template <int dim>
inline bool wellConditioned(const MomentMatrix<dim>& A, double minRcond) {
    Eigen::SelfAdjointEigenSolver<MomentMatrix<dim>> eig;
    if constexpr (dim == 2) eig.computeDirect(A, Eigen::EigenvaluesOnly);
    else eig.compute(A, Eigen::EigenvaluesOnly);
    const auto& lambda = eig.eigenvalues();  // ascending
    return eig.info() == Eigen::Success && lambda[dim] > 0 && lambda[0] >= minRcond * lambda[dim];
}

//- C = A^-1, or the Shepard fallback where the reciprocal condition number
//  of A is below minRcond; returns true when corrected.
//  The inverse is Eigen's closed form (cofactors) for 3 x 3 and 4 x 4. The
//  decision is that of the eigenvalue test, without solving for eigenvalues
//  where it is certain: with Frobenius norms, r_F = 1 / (|A|_F |C|_F) bounds
//  the reciprocal condition number r = 1 / (|A|_2 |C|_2) as r_F <= r <= n r_F
//  (|M|_2 <= |M|_F <= sqrt(n) |M|_2), so r_F >= minRcond corrects and
//  n r_F < minRcond falls back; only in between do the eigenvalues decide.
template <int dim>
inline bool invertMoments(const SymmetricMoments<dim>& A, SymmetricMoments<dim>& C, double minRcond) {
    constexpr int n = dim + 1;
    const MomentMatrix<dim> Af = A.full();
    const double det = Af.determinant();
    const MomentMatrix<dim> inv = Af.inverse();  // adjugate / det: finite wherever det != 0
    const double rF = 1 / (Af.norm() * inv.norm());
    const bool bounded = det > 0 && std::isfinite(rF);
    bool ok;
    if (bounded && rF >= minRcond) ok = true;
    else if (bounded && n * rF < minRcond) ok = false;
    else ok = wellConditioned<dim>(Af, minRcond) && det > 0;
    if (ok) {
        C.setFull(inv);
        return true;
    }
    C.v.setZero();
    C.v[0] = A.v[0] > 0 ? 1 / A.v[0] : 0;
    return false;
}

}  // namespace msph
