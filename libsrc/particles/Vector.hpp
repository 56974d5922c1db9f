// mSPH: the small fixed-size vector used for positions, velocities, forces.
#pragma once

#include <Eigen/Core>

// Forces a small function into the pair loop that calls it (GCC leaves the
// pair lambdas and what they call out of line otherwise: a call per pair).
#define MSPH_INLINE __attribute__((always_inline))

namespace msph {

template <int dim>
using Vector = Eigen::Matrix<double, dim, 1>;

//- y += s x, component by component: in the large pair loops GCC leaves Eigen's
//  scaled-vector updates out of line (a call per update per pair).
template <int dim>
MSPH_INLINE inline void addScaled(Vector<dim>& y, double s, const Vector<dim>& x) {
    for (int d = 0; d < dim; ++d) y[d] += s * x[d];
}

//- y = a + b for fixed-size Eigen matrices, element by element (the same reason).
template <class Matrix>
MSPH_INLINE inline void assignSum(Matrix& y, const Matrix& a, const Matrix& b) {
    for (int k = 0; k < Matrix::SizeAtCompileTime; ++k) y.data()[k] = a.data()[k] + b.data()[k];
}

}  // namespace msph
