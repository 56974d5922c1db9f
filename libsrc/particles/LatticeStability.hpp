// mSPH: whether a kernel holds the particles' lattice at rest under pressure.
//
// blockParticles fills fluid on a simple cubic (square in 2D) lattice of
// spacing dx. At rest under a uniform pressure p0 the plain SPH momentum
// equation, du_a/dt = -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab, with
// continuity and p = p0 + c0^2 (rho - rho0), linearised for a displacement
// xi_a = xi exp(i k . x_a) of the lattice (R the lattice vectors, V = dx^dim,
// H the Hessian of W):
//     dx^2 xi'' = -[ c0^2 g g^T + 2 (p0/rho0) K ] xi,
//     g = sum_R V grad W(R) sin(k . R) dx,   K = sum_R V H(R) (1 - cos(k . R)) dx^2
// (p0 << rho0 c0^2). Sound stiffens the displacement along g only; across it,
// and wherever g = 0, only the pressure's term K acts, and a negative
// eigenvalue lambda of K there is a mode that grows as
// exp(sqrt(-2 lambda p0/rho0) t / dx), whatever c0: the lattice rearranges
// unless something dissipates (artificial viscosity does; laminar viscosity
// and SPS at rest do not). lambdaMin is the lowest such eigenvalue over the
// Brillouin zone [0, pi/dx]^dim (by the lattice's symmetry the rest repeats
// it), sampled on a grid with `samples` intervals per axis, zero included.
// The corrected gradient's own terms are not analysed here: the stabilised
// form carries half of this plain term (README, Stability).
#pragma once

#include "particles/SmoothingKernel.hpp"
#include "particles/Vector.hpp"

#include <string>
#include <utility>
#include <vector>

namespace msph {

//- The lattice sums above for one kernel and hdx (dx = 1): K and g at any wave vector.
template <int dim>
class LatticeSums {
public:
    using Matrix = Eigen::Matrix<double, dim, dim>;
    LatticeSums(const SmoothingKernel& kernel, double hdx);
    //- K and g at wave vector k [1/dx].
    std::pair<Matrix, Vector<dim>> at(const Vector<dim>& k) const;

private:
    std::vector<Vector<dim>> R_, gradW_;  // the lattice vectors within the support, V grad W(R)
    std::vector<Matrix> H_;               // V H(R)
};

struct LatticeStability {
    double lambdaMin = 0;                  // lowest eigenvalue of K across g (dimensionless): < 0 unstable
    //- Stable within the sampling (a tolerance of 1e-6, round-off of the lattice sums).
    bool stable() const { return lambdaMin >= -1e-6; }
    //- The growth rate of the unstable mode in sqrt(p0/rho0)/dx (0 where stable).
    double growthRate() const;
};

LatticeStability latticeStability(const SmoothingKernel& kernel, int dim, double hdx, int samples = 20);

//- A warning for a case whose kernel and hdx do not hold the lattice at rest and whose
//  viscosity model does not damp it; empty where the lattice is stable or the model is
//  artificial viscosity. Names the stable hdx of each registered kernel nearest to hdx.
std::string latticeWarning(const std::string& kernel, int dim, double hdx, const std::string& viscosityModel);

}  // namespace msph
