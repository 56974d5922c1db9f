// mSPH: the small fixed-size vector used for positions, velocities, forces.
#pragma once

#include <Eigen/Core>

namespace msph {

template <int dim>
using Vector = Eigen::Matrix<double, dim, 1>;

}  // namespace msph
