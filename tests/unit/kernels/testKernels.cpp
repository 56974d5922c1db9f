// Kernel normalisation, gradient antisymmetry and the gradient's integral
// (moment) properties, on fine lattices, for every built-in kernel in 2D and 3D.
#include "kernels/CubicSpline.hpp"
#include "kernels/KernelFunction.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace msph;

namespace {

// Lattice sums over spacing dx around a point offset from the lattice, so
// no symmetry hides an error. Returns sum V W, sum V gradW, sum V (x_b - x_a) (x) gradW.
template <class K, int dim>
struct Moments {
    double sumW = 0;
    Vector<dim> sumGrad = Vector<dim>::Zero();
    Eigen::Matrix<double, dim, dim> first = Eigen::Matrix<double, dim, dim>::Zero();
};

template <class K, int dim>
Moments<K, dim> latticeMoments(double h, double dx) {
    const KernelFunction<K, dim> k;
    Moments<K, dim> m;
    const int n = static_cast<int>(std::ceil(K::support * h / dx)) + 1;
    Vector<dim> xa;
    for (int d = 0; d < dim; ++d) xa[d] = (0.31 + 0.17 * d) * dx;
    const double V = std::pow(dx, dim);
    const int nz = dim == 3 ? n : 0;
    for (int kz = -nz; kz <= nz; ++kz)
        for (int j = -n; j <= n; ++j)
            for (int i = -n; i <= n; ++i) {
                Vector<dim> xb;
                xb[0] = i * dx;
                xb[1] = j * dx;
                if constexpr (dim == 3) xb[2] = kz * dx;
                const Vector<dim> x_ab = xa - xb;
                const double r = x_ab.norm();
                m.sumW += V * k.W(r, h);
                if (r == 0) continue;
                const Vector<dim> grad = x_ab / r * k.dWdr(r, h);
                m.sumGrad += V * grad;
                m.first += V * grad * (xb - xa).transpose();
            }
    return m;
}

template <class K, int dim>
void checkKernel(double pointsPerH) {
    const double h = 0.013;
    const auto m = latticeMoments<K, dim>(h, h / pointsPerH);
    EXPECT_NEAR(m.sumW, 1.0, 1e-6) << K::typeName << " " << dim << "D";
    for (int d = 0; d < dim; ++d) EXPECT_NEAR(m.sumGrad[d] * h, 0.0, 1e-6) << K::typeName;
    // sum_b V_b (x_b - x_a)_j (grad_a W_ab)_i = delta_ij: the gradient of x is I.
    EXPECT_LT((m.first - Eigen::Matrix<double, dim, dim>::Identity()).cwiseAbs().maxCoeff(), 1e-6) << K::typeName;
}

template <class K, int dim>
void checkShape() {
    const KernelFunction<K, dim> k;
    const double h = 0.7;
    EXPECT_LT(k.W(K::support * h, h), 1e-12 * k.W(0, h)) << "vanishes at the support radius";
    EXPECT_EQ(k.W(K::support * h * 1.001, h), 0.0);
    double prev = k.W(0, h);
    EXPECT_GT(prev, 0);
    for (int i = 1; i <= 100; ++i) {
        const double r = i * K::support * h / 100;
        const double w = k.W(r, h);
        EXPECT_LE(w, prev) << "monotone";
        prev = w;
        // dW/dr against a centred difference
        const double e = 1e-6 * h;
        if (r + e < K::support * h)
            EXPECT_NEAR(k.dWdr(r, h), (k.W(r + e, h) - k.W(r - e, h)) / (2 * e), 1e-5 * std::abs(k.W(0, h)) / h);
    }
}

}  // namespace

TEST(Kernels, NormalisedAndFirstMoments2D) {
    checkKernel<CubicSpline<2>, 2>(40);
    checkKernel<WendlandC2<2>, 2>(40);
    checkKernel<QuinticSpline<2>, 2>(40);
}

TEST(Kernels, NormalisedAndFirstMoments3D) {
    checkKernel<CubicSpline<3>, 3>(20);
    checkKernel<WendlandC2<3>, 3>(20);
    checkKernel<QuinticSpline<3>, 3>(20);
}

TEST(Kernels, ShapeAndDerivative) {
    checkShape<CubicSpline<2>, 2>();
    checkShape<CubicSpline<3>, 3>();
    checkShape<WendlandC2<2>, 2>();
    checkShape<WendlandC2<3>, 3>();
    checkShape<QuinticSpline<2>, 2>();
    checkShape<QuinticSpline<3>, 3>();
}

TEST(Kernels, CubicSplineConstantsAreThePapersCorrected) {
    // 10/(7 pi h^2) in 2D and 1/(pi h^3) in 3D (the paper's 3D constant is a slip).
    const double h = 0.5;
    EXPECT_NEAR((KernelFunction<CubicSpline<2>, 2>().W(0, h)), 10 / (7 * M_PI * h * h), 1e-14);
    EXPECT_NEAR((KernelFunction<CubicSpline<3>, 3>().W(0, h)), 1 / (M_PI * h * h * h), 1e-14);
}

TEST(Kernels, GradientIsAntisymmetric) {
    const KernelFunction<CubicSpline<3>, 3> k;
    const double h = 0.01;
    const Vector<3> xa(0.001, 0.004, -0.002), xb(0.009, -0.003, 0.005);
    const Vector<3> x_ab = xa - xb, x_ba = xb - xa;
    const double r = x_ab.norm();
    const Vector<3> gradA = x_ab / r * k.dWdr(r, h), gradB = x_ba / r * k.dWdr(r, h);
    EXPECT_LT((gradA + gradB).norm(), 1e-12 * gradA.norm());
    EXPECT_GT(gradA.norm(), 0);
    EXPECT_LT(gradA.dot(x_ab), 0) << "the kernel decreases away from a";
}
