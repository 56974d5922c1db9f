// The lattice analysis of particles/LatticeStability.hpp: the kernels' second
// derivatives, its linearisation against the SPH pressure force on a displaced
// lattice, and what it finds for the built-in kernels (README, Stability).
#include "kernels/CubicSpline.hpp"
#include "kernels/KernelFunction.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"
#include "core/Libraries.hpp"
#include "particles/LatticeStability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace msph;

namespace {

template <class K, int dim>
void expectSecondDerivative() {
    const KernelFunction<K, dim> k;
    const double h = 1.3, e = 1e-5;
    for (double q = 0.05; q < K::support; q += 0.0731) {
        const double r = q * h;
        const double fd = (k.dWdr(r + e, h) - k.dWdr(r - e, h)) / (2 * e);
        EXPECT_NEAR(k.d2Wdr2(r, h), fd, 1e-6 * (1 + std::abs(fd))) << K::typeName << " " << dim << "D at q = " << q;
    }
}

//- K xi from its definition, by the force on particle a = 0 of a lattice displaced by
//  xi_b = eps e cos(k . x_b): -sum_b grad_a W(x_a - x_b) is the uniform pressure's force
//  per 2 m p0 / rho0^2, and its change is -K (eps e) to first order in eps.
template <int dim>
Vector<dim> forceChange(const SmoothingKernel& kernel, double hdx, const Vector<dim>& k, const Vector<dim>& e, double eps) {
    const int n = static_cast<int>(std::ceil(kernel.support() * hdx)) + 1;
    const Vector<dim> xi_a = eps * e;
    Vector<dim> F = Vector<dim>::Zero(), F0 = Vector<dim>::Zero();
    const int nz = dim == 3 ? n : 0;
    for (int kz = -nz; kz <= nz; ++kz)
        for (int j = -n; j <= n; ++j)
            for (int i = -n; i <= n; ++i) {
                Vector<dim> x_b;
                x_b[0] = i;
                x_b[1] = j;
                if constexpr (dim == 3) x_b[2] = kz;
                if (x_b.squaredNorm() == 0) continue;
                auto gradW = [&](const Vector<dim>& x_ab) -> Vector<dim> {
                    const double r = x_ab.norm();
                    return r < kernel.support() * hdx ? Vector<dim>(x_ab / r * kernel.dWdr(r, hdx)) : Vector<dim>::Zero();
                };
                const Vector<dim> xi_b = eps * std::cos(k.dot(x_b)) * e;
                F -= gradW(xi_a - x_b - xi_b);
                F0 -= gradW(-x_b);
            }
    return F - F0;
}

//- A user's kernel with W and dW/dr only: d2Wdr2 is SmoothingKernel's finite difference.
struct GradientOnly final : SmoothingKernel {
    KernelFunction<WendlandC2<3>, 3> k;
    double support() const override { return k.support(); }
    double W(double r, double h) const override { return k.W(r, h); }
    double dWdr(double r, double h) const override { return k.dWdr(r, h); }
};

}  // namespace

TEST(LatticeStability, KernelSecondDerivativesMatchTheirGradients) {
    const GradientOnly user;
    for (double r : {0.0, 0.3, 1.1, 2.5})
        EXPECT_NEAR(user.d2Wdr2(r, 1.4), user.k.d2Wdr2(r, 1.4), 1e-5 * std::abs(user.k.d2Wdr2(0, 1.4))) << r;
    expectSecondDerivative<CubicSpline<2>, 2>();
    expectSecondDerivative<CubicSpline<3>, 3>();
    expectSecondDerivative<WendlandC2<2>, 2>();
    expectSecondDerivative<WendlandC2<3>, 3>();
    expectSecondDerivative<QuinticSpline<2>, 2>();
    expectSecondDerivative<QuinticSpline<3>, 3>();
}

// LatticeSums' K against the force of a displaced lattice: a wave along the zone edge,
// where g = 0 and K alone acts, for the mode the analysis reports unstable (cubic spline,
// 3D, hdx 1.25): the force pushes the displacement further (e . dF > 0), as K's negative
// eigenvalue says, and with its size (K e eps) to O(eps^2).
TEST(LatticeStability, LinearisationMatchesTheDisplacedLatticeForce) {
    const KernelFunction<CubicSpline<3>, 3> kernel;
    const double hdx = 1.25;
    for (const Vector<3>& k : {Vector<3>(std::numbers::pi, 0, 0), Vector<3>(std::numbers::pi, std::numbers::pi, 0),
                               Vector<3>(0.8 * std::numbers::pi, 0.8 * std::numbers::pi, 0.6 * std::numbers::pi)})
        for (const Vector<3>& e : {Vector<3>(1, 0, 0), Vector<3>(0, 1, 0), Vector<3>(0, 0, 1)}) {
            const Eigen::Matrix3d K = LatticeSums<3>(kernel, hdx).at(k).first;
            const double eps = 1e-5;
            const Vector<3> dF = forceChange<3>(kernel, hdx, k, e, eps);
            EXPECT_NEAR((dF + eps * K * e).norm(), 0, 1e-3 * eps * (K * e).norm() + 1e-14) << k.transpose() << " / " << e.transpose();
        }
    // The unstable mode: at k = pi (0.8, 0.8, 0.6)/dx the analysis finds a negative eigenvalue
    const LatticeStability s = latticeStability(kernel, 3, hdx);
    ASSERT_LT(s.lambdaMin, 0);
}

// What the README's table says: in 3D the cubic spline's lattice is unstable at every
// hdx tried, Wendland C2's is stable at hdx 1.4; in 2D the cubic spline's is stable at
// 1.2 and unstable at 1.25 (weakly: a tenth of the 3D rate's square).
TEST(LatticeStability, BuiltInKernels) {
    const KernelFunction<CubicSpline<3>, 3> cubic3;
    const KernelFunction<WendlandC2<3>, 3> wendland3;
    const KernelFunction<CubicSpline<2>, 2> cubic2;
    for (double hdx : {1.0, 1.1, 1.2, 1.25, 1.3, 1.4, 1.5, 1.73, 2.0}) EXPECT_FALSE(latticeStability(cubic3, 3, hdx).stable()) << hdx;
    const LatticeStability c3 = latticeStability(cubic3, 3, 1.25), w3 = latticeStability(wendland3, 3, 1.4);
    EXPECT_LT(c3.lambdaMin, -0.01);
    EXPECT_GT(c3.growthRate(), 0.14);
    EXPECT_TRUE(w3.stable()) << w3.lambdaMin;
    EXPECT_EQ(w3.growthRate(), 0);
    EXPECT_FALSE(latticeStability(wendland3, 3, 1.25).stable());
    EXPECT_TRUE(latticeStability(cubic2, 2, 1.2).stable());
    const LatticeStability c2 = latticeStability(cubic2, 2, 1.25);
    EXPECT_FALSE(c2.stable());
    EXPECT_LT(c2.growthRate(), c3.growthRate());
}

// The dynamical matrix (central differences of the force on one particle, each neighbour within
// two supports displaced, the lattice's symmetries used) against the closed form for the plain
// term, at wave vectors inside the zone, on its edge and at its corner.
TEST(LatticeStability, DynamicalMatrixMatchesTheClosedForm) {
    const KernelFunction<CubicSpline<3>, 3> cubic3;
    const KernelFunction<WendlandC2<2>, 2> wendland2;
    const double pi = std::numbers::pi;
    for (const Vector<3>& k : {Vector<3>(pi, 0, 0), Vector<3>(0.8 * pi, 0.8 * pi, 0.6 * pi), Vector<3>(0.3, 1.1, 2.0)}) {
        const Eigen::Matrix3d K = LatticeSums<3>(cubic3, 1.25).at(k).first;
        EXPECT_LT((latticeStiffness<3>(cubic3, 1.25, PressureForm::plain, k) - K).norm(), 1e-6 * K.norm()) << k.transpose();
    }
    for (const Vector<2>& k : {Vector<2>(pi, pi), Vector<2>(0.4, 2.5)}) {
        const Eigen::Matrix2d K = LatticeSums<2>(wendland2, 1.5).at(k).first;
        EXPECT_LT((latticeStiffness<2>(wendland2, 1.5, PressureForm::plain, k) - K).norm(), 1e-6 * K.norm()) << k.transpose();
    }
    // the stabilised form is the mean of the conservative corrected one and the plain one
    const Vector<3> k(0.8 * pi, 0.8 * pi, 0.6 * pi);
    const Eigen::MatrixXd mean = 0.5 * (latticeStiffness<3>(cubic3, 1.25, PressureForm::correctedConservative, k) +
                                        latticeStiffness<3>(cubic3, 1.25, PressureForm::plain, k));
    EXPECT_LT((latticeStiffness<3>(cubic3, 1.25, PressureForm::correctedStabilised, k) - mean).norm(), 1e-6 * mean.norm());
}

// The corrected forms, against what the still-water runs found (README, Stability): in 2D with
// the cubic spline mSPH-T-K's stabilised form holds the lattice at hdx 1.25 and not at 1.2 (the
// tank at 1.2 moved at 6% of sqrt(g d) within 0.2 s), the conservative form at neither
// (tutorials/stillWater2D: 17% by 1 s); the consistent form exerts no force at all. In 3D
// Wendland C2 at hdx 1.4 (mSPH-T-K's slow growth) is unstable for the stabilised form, at 1.45
// stable for it and for the plain term.
TEST(LatticeStability, CorrectedForms) {
    const KernelFunction<CubicSpline<2>, 2> cubic2;
    const KernelFunction<WendlandC2<3>, 3> wendland3;
    const LatticeStability s125 = latticeStability(cubic2, 2, 1.25, PressureForm::correctedStabilised);
    const LatticeStability s120 = latticeStability(cubic2, 2, 1.2, PressureForm::correctedStabilised);
    EXPECT_TRUE(s125.stable()) << s125.lambdaMin;
    EXPECT_FALSE(s120.stable());
    EXPECT_GT(s120.growthRate(), 0.2);
    EXPECT_GT(latticeStability(cubic2, 2, 1.25, PressureForm::correctedConservative).growthRate(), 0.2);
    EXPECT_GT(latticeStability(cubic2, 2, 1.2, PressureForm::correctedConservative).growthRate(), 0.2);
    const LatticeStability consistent = latticeStability(cubic2, 2, 1.25, PressureForm::correctedConsistent);
    EXPECT_TRUE(consistent.neutral);
    EXPECT_FALSE(consistent.stable());
    EXPECT_FALSE(latticeStability(wendland3, 3, 1.4, PressureForm::correctedStabilised).stable());
    EXPECT_TRUE(latticeStability(wendland3, 3, 1.45, PressureForm::correctedStabilised).stable());
    EXPECT_TRUE(latticeStability(wendland3, 3, 1.45).stable());
    EXPECT_EQ(pressureForm(false, "stabilised"), PressureForm::plain);
    EXPECT_EQ(pressureForm(true, "stabilised"), PressureForm::correctedStabilised);
    EXPECT_EQ(pressureForm(true, "conservative"), PressureForm::correctedConservative);
    EXPECT_EQ(pressureForm(true, "consistent"), PressureForm::correctedConsistent);
}

// The warning msphFoam prints: for the cubic spline in 3D without artificial viscosity, naming
// stable choices for the case's pressure form; none with artificial viscosity or a stable choice.
TEST(LatticeStability, Warning) {
    std::string error;
    ASSERT_TRUE(loadLibrary("msphKernels", error)) << error;
    const std::string w = latticeWarning("cubicSpline", 3, 1.25, "laminarSPS");
    EXPECT_NE(w.find("unstable"), std::string::npos) << w;
    EXPECT_NE(w.find("wendlandC2 with hdx 1.40"), std::string::npos) << w;
    EXPECT_EQ(latticeWarning("cubicSpline", 3, 1.25, "artificial"), "");
    EXPECT_EQ(latticeWarning("wendlandC2", 3, 1.4, "laminarSPS"), "");
    // mSPH-T-K: the 2D tutorials' choice holds; hdx 1.2, stable for the plain term, does not
    EXPECT_EQ(latticeWarning("cubicSpline", 2, 1.25, "laminarSPS", PressureForm::correctedStabilised), "");
    const std::string k = latticeWarning("cubicSpline", 2, 1.2, "laminarSPS", PressureForm::correctedStabilised);
    EXPECT_NE(k.find("corrected stabilised"), std::string::npos) << k;
    EXPECT_NE(k.find("cubicSpline with hdx 1.25"), std::string::npos) << k;
    const std::string k3 = latticeWarning("wendlandC2", 3, 1.4, "laminarSPS", PressureForm::correctedStabilised);
    EXPECT_NE(k3.find("wendlandC2 with hdx 1.45"), std::string::npos) << k3;
    EXPECT_NE(latticeWarning("cubicSpline", 2, 1.25, "laminar", PressureForm::correctedConsistent).find("no force"),
              std::string::npos);
}
