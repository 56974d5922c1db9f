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
//
// With the completeness correction (kernelCorrection completeness) the
// pressure force is one of the corrected forms of momentumGradient, and the
// sums above have no closed form: the uniform pressure's force on particle 0,
// with every C_b formed from the displaced positions, is differentiated by
// central differences with respect to each particle j within two supports
// (the reach of C_b), which gives the dynamical matrix D_0j and
// K(k) = -1/2 sum_j D_0j cos(k . x_j) (the same K for the plain form, a test
// checks). Sound then changes the density by the corrected gradient's g_c
// and pushes along the form's own g_m (g_c for conservative, (g + g_c)/2 for
// stabilised): dx^2 xi'' = -[c0^2 g_m g_c^T + 2 (p0/rho0) K] xi, not
// symmetric, so the limit c0 -> infinity is not taken (where g_c . g_m is
// small or negative, sound itself grows): the eigenvalues are those of
// (rho0 c0^2 / 2 p0) g_m g_c^T + K at rho0 c0^2 / p0 = 200 (c0 = 10 sqrt(g d),
// p0 half the hydrostatic pressure at depth d), and a complex one grows too.
// The consistent corrected form has no uniform-pressure force at all
// (sum_b V_b G_ab = 0 for any arrangement): neutral, nothing holds the lattice.
#pragma once

#include "particles/SmoothingKernel.hpp"
#include "particles/Vector.hpp"

#include <cmath>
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

//- The pressure force analysed: standard SPH's (either uncorrected momentum form: at a
//  uniform pressure both are the plain term), or a corrected form of momentumGradient.
enum class PressureForm { plain, correctedConsistent, correctedConservative, correctedStabilised };

//- The form a case's settings select (kernelCorrection, momentumGradient).
PressureForm pressureForm(bool corrected, const std::string& momentumGradient);

struct LatticeStability {
    double lambdaMin = 0;  // lowest (real part of an) eigenvalue of K across g (dimensionless): < 0 unstable
    double growth = 0;     // the fastest growth, max Re sqrt(-2 lambda), in sqrt(p0/rho0)/dx
    bool neutral = false;  // K = 0 over the whole zone: no force holds the lattice
    //- Stable within the sampling (a tolerance of 1e-6 on lambda, round-off of the sums).
    bool stable() const { return !neutral && growth <= std::sqrt(2e-6); }
    //- The growth rate of the unstable mode in sqrt(p0/rho0)/dx (0 where stable).
    double growthRate() const { return stable() ? 0 : growth; }
};

LatticeStability latticeStability(const SmoothingKernel& kernel, int dim, double hdx,
                                  PressureForm form = PressureForm::plain, int samples = 20);

//- K(k) of a form by its dynamical matrix (the plain one included: unit test
//  LatticeStability.DynamicalMatrixMatchesTheClosedForm checks it against LatticeSums).
template <int dim>
Eigen::MatrixXd latticeStiffness(const SmoothingKernel& kernel, double hdx, PressureForm form, const Vector<dim>& k);

//- A warning for a case whose kernel and hdx do not hold the lattice at rest with its
//  pressure form and whose viscosity model does not damp it; empty where the lattice is
//  stable or the model is artificial viscosity. Names the stable hdx of each registered
//  kernel nearest to hdx, for the same form, and with pairDamping (its alpha) > 0 what the
//  pair damping was measured to do to the motion.
std::string latticeWarning(const std::string& kernel, int dim, double hdx, const std::string& viscosityModel,
                           PressureForm form = PressureForm::plain, double pairDamping = 0);

}  // namespace msph
