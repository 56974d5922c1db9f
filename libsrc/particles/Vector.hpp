// mSPH: the small fixed-size vector used for positions, velocities, forces.
#pragma once

#include <Eigen/Core>

// Forces a small function into the pair loop that calls it (GCC leaves the
// pair lambdas and what they call out of line otherwise: a call per pair).
#define MSPH_INLINE __attribute__((always_inline))

namespace msph {

template <int dim>
using Vector = Eigen::Matrix<double, dim, 1>;

}  // namespace msph
