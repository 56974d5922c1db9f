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

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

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
    //  assembled (in memory it stalled the pair loop: a store-forwarding stall).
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
//  with p = [1, y], laid out across the neighbours: the caller writes, per
//  neighbour k, the weights w and w', y and u_ba into blocks of `lanes`
//  (resize(), w(), y(), ...; the tail of the last block is zeroed by pad()),
//  and the sums run over blocks with one neighbour in each lane (GCC's
//  vector extension, also Clang's; a block is one register: eight lanes with
//  AVX-512, four with AVX2).
//  Every sum's accumulator is touched at a constant index only, so that they
//  stay in registers; the kernel evaluation before them vectorises over the
//  neighbours the same way (SphPass::gather). The same sums as Eigen's outer
//  products to rounding (unit test CompletenessCorrection.BlockSumsMatchEigen*).
template <int dim>
struct NeighbourhoodSums {
    static_assert(dim == 2 || dim == 3);
    // a block is one vector register: eight doubles with AVX-512, four otherwise (with eight on
    // AVX2 each block took two registers and the 3D flux's 24 accumulators spilled to the stack)
#ifdef __AVX512F__
    static constexpr int lanes = 8, n = dim + 1;
#else
    static constexpr int lanes = 4, n = dim + 1;
#endif
    using Block = double __attribute__((vector_size(lanes * sizeof(double))));

    //- Room for k neighbours (whole blocks); the contents are the caller's to write. The arrays only
    //  grow (resized to each particle's count, they were zeroed wherever they grew back).
    void resize(std::size_t k) {
        count_ = k;
        if (w_.size() < blocks())
            for (auto* v : arrays()) v->resize(blocks());
    }
    std::size_t size() const { return count_; }
    double* w() { return data(w_); }
    double* wm() { return data(wm_); }
    double* y(int d) { return data(y_[d]); }
    double* u(int d) { return data(u_[d]); }
    //- Zero the last block beyond size(): those lanes add nothing.
    void pad() {
        const std::size_t end = blocks() * lanes;
        for (auto* v : arrays())
            for (std::size_t k = count_; k < end; ++k) data(*v)[k] = 0;
    }

    //- f(j) for j = 0 .. m-1 with j a constant.
    template <int m, class F>
    MSPH_INLINE static void unrolled(F&& f) {
        [&]<int... j>(std::integer_sequence<int, j...>) MSPH_INLINE { (f(std::integral_constant<int, j>{}), ...); }(
            std::make_integer_sequence<int, m>{});
    }

    //- A_a, as its upper triangle.
    SymmetricMoments<dim> moments() const {
        constexpr int size = SymmetricMoments<dim>::size;
        Block S[size] = {};
        for (std::size_t k = 0; k < blocks(); ++k) {
            Block p[n];
            p[0] = w_[k];  // row 0 carries w: S(0, j) = sum w p_j, S(i, j) = sum (w y_i) y_j
            unrolled<dim>([&](auto d) MSPH_INLINE { p[d() + 1] = y_[d()][k]; });
            unrolled<n>([&](auto i) MSPH_INLINE {
                const Block wp = i() == 0 ? p[0] : p[0] * p[i()];
                unrolled<n - i()>([&](auto jj) MSPH_INLINE {
                    constexpr int j = i() + jj();
                    S[SymmetricMoments<dim>::index(i(), j)] += j == 0 ? wp : wp * p[j];
                });
            });
        }
        SymmetricMoments<dim> A;
        unrolled<size>([&](auto i) MSPH_INLINE { A.v[i()] = sum(S[i()]); });
        return A;
    }
    //- N_a (weights w) or M_a (weights w'): sum weight p u^T, (d+1) x d.
    Eigen::Matrix<double, n, dim> flux(bool primed) const {
        const std::vector<Block>& weight = primed ? wm_ : w_;
        Block S[n][dim] = {};
        for (std::size_t k = 0; k < blocks(); ++k) {
            Block wp[n];
            wp[0] = weight[k];
            unrolled<dim>([&](auto d) MSPH_INLINE { wp[d() + 1] = wp[0] * y_[d()][k]; });
            unrolled<dim>([&](auto j) MSPH_INLINE {
                const Block u = u_[j()][k];
                unrolled<n>([&](auto i) MSPH_INLINE { S[i()][j()] += wp[i()] * u; });
            });
        }
        Eigen::Matrix<double, n, dim> X;
        unrolled<n>([&](auto i) MSPH_INLINE { unrolled<dim>([&](auto j) MSPH_INLINE { X(i(), j()) = sum(S[i()][j()]); }); });
        return X;
    }

private:
    static double sum(const Block& b) {
        double s = 0;
        for (int l = 0; l < lanes; ++l) s += b[l];
        return s;
    }
    static double* data(std::vector<Block>& v) { return reinterpret_cast<double*>(v.data()); }
    std::array<std::vector<Block>*, 2 + 2 * dim> arrays() {
        std::array<std::vector<Block>*, 2 + 2 * dim> a;
        a[0] = &w_;
        a[1] = &wm_;
        for (int d = 0; d < dim; ++d) {
            a[2 + d] = &y_[d];
            a[2 + dim + d] = &u_[d];
        }
        return a;
    }

    //- The blocks the neighbours fill.
    std::size_t blocks() const { return (count_ + lanes - 1) / lanes; }

    std::size_t count_ = 0;
    std::vector<Block> w_, wm_, y_[dim], u_[dim];
};

//- The eigenvalues of the symmetric A, ascending (all NaN where the solver fails).
template <int dim>
inline MomentVector<dim> momentEigenvalues(const MomentMatrix<dim>& A) {
    Eigen::SelfAdjointEigenSolver<MomentMatrix<dim>> eig;
    if constexpr (dim == 2) eig.computeDirect(A, Eigen::EigenvaluesOnly);
    else eig.compute(A, Eigen::EigenvaluesOnly);
    if (eig.info() != Eigen::Success) return MomentVector<dim>::Constant(std::nan(""));
    return eig.eigenvalues();
}

//- Whether the reciprocal condition number lambda_min / lambda_max of the
//  symmetric A is at least minRcond, by its eigenvalues.
template <int dim>
inline bool wellConditioned(const MomentMatrix<dim>& A, double minRcond) {
    const MomentVector<dim> lambda = momentEigenvalues<dim>(A);
    return lambda[dim] > 0 && lambda[0] >= minRcond * lambda[dim];
}

//- C = A^-1, or the Shepard fallback where the reciprocal condition number
//  of A is below minRcond; returns true when corrected.
//  The inverse is Eigen's closed form (cofactors) for 3 x 3 and 4 x 4. The
//  decision is that of the eigenvalue test, without solving for eigenvalues
//  where it is certain: with Frobenius norms, r_F = 1 / (|A|_F |C|_F) bounds
//  the reciprocal condition number r = 1 / (|A|_2 |C|_2) as r_F <= r <= n r_F
//  (|M|_2 <= |M|_F <= sqrt(n) |M|_2), so r_F >= minRcond corrects and
//  n r_F < minRcond falls back (compared squared); only in between do the eigenvalues decide.
//  In 2D the 3 x 3 inverse is written out from A's six numbers (its cofactors are symmetric too):
//  Eigen's took 7-8% of a 2D mSPH-T-K step.
template <int dim>
inline bool invertMoments(const SymmetricMoments<dim>& A, SymmetricMoments<dim>& C, double minRcond) {
    constexpr int n = dim + 1;
    // det A and, where it is positive, C = A^-1 and |A|_F^2 |C|_F^2 (1 / r_F^2: neither a square
    // root nor a second division on the particle's chain)
    double det, normProduct = 0;
    if constexpr (dim == 2) {
        // the upper triangle: a b c / d e / f
        const double a = A.v[0], b = A.v[1], c = A.v[2], d = A.v[3], e = A.v[4], f = A.v[5];
        const double c00 = d * f - e * e, c01 = c * e - b * f, c02 = b * e - c * d;
        det = a * c00 + b * c01 + c * c02;
        if (det > 0) {
            const double r = 1 / det;
            C.v << c00 * r, c01 * r, c02 * r, (a * f - c * c) * r, (b * c - a * e) * r, (a * d - b * b) * r;
            // |M|_F^2 of a symmetric M from its upper triangle: the off-diagonal terms twice
            const auto frobenius2 = [](const auto& v) MSPH_INLINE {
                return v[0] * v[0] + v[3] * v[3] + v[5] * v[5] + 2 * (v[1] * v[1] + v[2] * v[2] + v[4] * v[4]);
            };
            normProduct = frobenius2(A.v) * frobenius2(C.v);
        }
    } else {
        const MomentMatrix<dim> Af = A.full();
        MomentMatrix<dim> inv;  // adjugate / det, formed (with det, once) only where det != 0
        bool invertible;
        Af.computeInverseAndDetWithCheck(inv, det, invertible, 0.0);
        if (det > 0) {
            C.setFull(inv);
            normProduct = Af.squaredNorm() * inv.squaredNorm();
        }
    }
    bool ok = false;  // det <= 0 (or NaN): never corrected, as the eigenvalue test decides too
    if (det > 0) {
        const double min2 = minRcond * minRcond;
        const bool bounded = normProduct > 0 && !std::isnan(normProduct);
        if (bounded && normProduct * min2 <= 1) ok = true;           // r_F >= minRcond
        else if (bounded && normProduct * min2 > n * n) ok = false;  // n r_F < minRcond
        else ok = wellConditioned<dim>(A.full(), minRcond);
    }
    if (ok) return true;
    C.v.setZero();
    C.v[0] = A.v[0] > 0 ? 1 / A.v[0] : 0;
    return false;
}

}  // namespace msph
