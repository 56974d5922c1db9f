// The pair damping (msphSchemes pairDamping { alpha; }, SphPass.hpp): artificial viscosity on the
// part of a fluid pair's approach w = u_ab . x_ab that the strain rate S = (grad u + grad u^T) / 2
// does not explain, w~ = w - x_ab . (S_a + S_b) x_ab / 2, taken as max(w, w~) where both are negative.
//
// - On a jittered block with random velocities and densities (laminarSPS, no correction: S from the
//   plain velocity gradient), what it adds to du/dt is the formula's, with S from a brute-force
//   velocity gradient, to 1e-10 of its largest term; both branches are taken (pairs that approach
//   but are explained by S, pairs it damps); its forces are internal, it only dissipates, and it
//   leaves continuity alone. With the kernel correction (laminarSPS and artificial viscosity, XSPH
//   off so that the velocity it sees is u) the same three properties.
// - A linear velocity field u = L x, compressive and shearing, with the kernel correction, which
//   differentiates it exactly: the particles whose neighbours all have full neighbourhoods receive
//   nothing beyond round-off (below 1e-9 of what artificial viscosity of the same alpha gives them
//   for the same field): the term leaves the resolved flow alone.
#include "../corrections/PassFixture.hpp"
#include "kernels/CubicSpline.hpp"
#include "kernels/KernelAt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace msph;
using msph::test::Patch;

namespace {

constexpr double alpha = 0.08;

//- The random state: velocities in [-1, 1], densities within 1%, pressures around 200 Pa.
template <int dim>
void randomise(Patch<dim>& patch, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    auto& P = patch.P;
    for (std::size_t a = 0; a < P.size(); ++a) {
        P.rho[a] = 1000 * (1 + 0.01 * u(gen));
        for (int d = 0; d < dim; ++d) P.u[a][d] = u(gen);
        patch.p[a] = 200 * (1 + u(gen));
    }
}

//- du/dt with the damping less du/dt without, and whether continuity was left alone.
template <int dim>
std::vector<Vector<dim>> addedByDamping(Patch<dim>& patch, const std::string& model, const std::string& correction) {
    const std::string coeffs = "laminarCoeffs { nu 1e-3; }\nartificialCoeffs { alpha 0.08; }\n";
    patch.s.pairDamping = 0;
    auto off = patch.pass(model, correction, coeffs);
    patch.run(*off);
    const auto drhoOff = patch.drho;
    const auto dudtOff = patch.dudt;
    patch.s.pairDamping = alpha;
    auto on = patch.pass(model, correction, coeffs);
    patch.run(*on);
    std::vector<Vector<dim>> extra(patch.P.size());
    long changed = 0;
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        changed += patch.drho[a] != drhoOff[a];
        extra[a] = patch.dudt[a] - dudtOff[a];
    }
    EXPECT_EQ(changed, 0) << model << "/" << correction << ": continuity is untouched";
    return extra;
}

//- Internal forces (no net force) and dissipation (power < 0), u being the velocity the term sees.
template <int dim>
void internalAndDissipative(const Patch<dim>& patch, const std::vector<Vector<dim>>& extra, const std::string& where) {
    const auto& P = patch.P;
    double power = 0, scale = 0;
    Vector<dim> net = Vector<dim>::Zero();
    for (std::size_t a = 0; a < P.size(); ++a) {
        power += P.m[a] * P.u[a].dot(extra[a]);
        net += P.m[a] * extra[a];
        scale += P.m[a] * extra[a].norm();
    }
    EXPECT_GT(scale, 0) << where << ": the damping acts on a random field";
    EXPECT_LT(net.norm(), 1e-12 * scale) << where << ": its forces are internal";
    EXPECT_LT(power, 0) << where << ": it only dissipates";
}

template <int dim>
void matchesTheFormula() {
    const int n = dim == 2 ? 12 : 6;
    Patch<dim> patch(n, 0.2, 5);
    randomise(patch, 11);
    const auto extra = addedByDamping(patch, "laminarSPS", "none");
    const std::string where = std::to_string(dim) + "D laminarSPS/none";
    internalAndDissipative(patch, extra, where);

    // the formula, by brute force over every pair within the support
    const auto& P = patch.P;
    const std::size_t N = P.size();
    const KernelAt<CubicSpline<dim>, dim> k(patch.s.h);
    const auto gradW = [&](std::size_t a, std::size_t b) {  // grad_a W_ab
        const Vector<dim> x_ab = P.x[a] - P.x[b];
        const double r = x_ab.norm();
        return Vector<dim>(x_ab * (k.dWdr(r * k.invh) / r));
    };
    const auto within = [&](std::size_t a, std::size_t b) {
        return a != b && (P.x[a] - P.x[b]).squaredNorm() < k.support2;
    };
    std::vector<Eigen::Matrix<double, dim, dim>> S(N);
    for (std::size_t a = 0; a < N; ++a) {
        Eigen::Matrix<double, dim, dim> L = Eigen::Matrix<double, dim, dim>::Zero();
        for (std::size_t b = 0; b < N; ++b)
            if (within(a, b)) L += (P.m[b] / P.rho[b]) * (P.u[b] - P.u[a]) * gradW(a, b).transpose();
        S[a] = 0.5 * (L + L.transpose());
    }
    double largest = 0, err = 0;
    long explained = 0, damped = 0;
    for (std::size_t a = 0; a < N; ++a) {
        Vector<dim> expected = Vector<dim>::Zero();
        for (std::size_t b = 0; b < N; ++b) {
            if (!within(a, b)) continue;
            const Vector<dim> x_ab = P.x[a] - P.x[b];
            const double w = (P.u[a] - P.u[b]).dot(x_ab);
            if (w >= 0) continue;
            const double unresolved = w - 0.5 * x_ab.dot((S[a] + S[b]) * x_ab);
            if (unresolved >= 0) {
                ++explained;
                continue;
            }
            ++damped;
            const double mu = patch.s.h * std::max(w, unresolved) / (x_ab.squaredNorm() + patch.s.eta2);
            const double Pi = -alpha * (patch.c[a] + patch.c[b]) * mu / (P.rho[a] + P.rho[b]);
            const Vector<dim> term = -P.m[b] * Pi * gradW(a, b);
            expected += term;
            largest = std::max(largest, term.norm());
        }
        err = std::max(err, (extra[a] - expected).norm());
    }
    EXPECT_GT(explained, 0) << where << ": approaching pairs that the strain rate explains";
    EXPECT_GT(damped, 0) << where << ": pairs it damps";
    EXPECT_LT(err, 1e-10 * largest) << where << ": largest difference from the formula";

    // with the kernel correction: XSPH off, so that the velocity it sees is u
    for (const char* model : {"laminarSPS", "artificial"}) {
        Patch<dim> corrected(n, 0.2, 5);
        corrected.s.xsphEpsilon = 0;
        randomise(corrected, 11);
        internalAndDissipative(corrected, addedByDamping(corrected, model, "completeness"),
                               std::to_string(dim) + "D " + model + "/completeness");
    }
}

template <int dim>
void leavesALinearFieldAlone() {
    const int n = dim == 2 ? 16 : 12;
    Patch<dim> patch(n, 0.2, 3);
    Eigen::Matrix<double, dim, dim> L;  // trace < 0: the field compresses, and it shears
    if constexpr (dim == 2) L << -0.6, 0.4, 0.1, -0.3;
    else L << -0.6, 0.4, 0.0, 0.1, -0.3, 0.2, -0.2, 0.3, -0.4;
    auto& P = patch.P;
    for (std::size_t a = 0; a < P.size(); ++a) P.u[a] = L * P.x[a];
    const auto extra = addedByDamping(patch, "laminarSPS", "completeness");

    // artificial viscosity of the same alpha on the same field, by brute force
    const KernelAt<CubicSpline<dim>, dim> k(patch.s.h);
    double viscous = 0, residual = 0;
    long deep = 0;
    for (std::size_t a = 0; a < P.size(); ++a) {
        if (!patch.deepInside(a, n, 5)) continue;  // 2 supports (5 dx) from every face
        ++deep;
        Vector<dim> av = Vector<dim>::Zero();
        for (std::size_t b = 0; b < P.size(); ++b) {
            const Vector<dim> x_ab = P.x[a] - P.x[b];
            const double r2 = x_ab.squaredNorm(), w = (P.u[a] - P.u[b]).dot(x_ab);
            if (b == a || r2 >= k.support2 || w >= 0) continue;
            const double r = std::sqrt(r2);
            const double Pi = -alpha * 2 * patch.c[a] * (patch.s.h * w / (r2 + patch.s.eta2)) / (2 * P.rho[a]);
            av -= P.m[b] * Pi * x_ab * (k.dWdr(r * k.invh) / r);
        }
        viscous = std::max(viscous, av.norm());
        residual = std::max(residual, extra[a].norm());
    }
    const std::string where = std::to_string(dim) + "D";
    EXPECT_GT(deep, 0) << where;
    EXPECT_GT(viscous, 0) << where << ": artificial viscosity acts on the compression";
    EXPECT_LT(residual, 1e-9 * viscous) << where << ": what the damping adds to a linear field";
}

}  // namespace

TEST(PairDamping, MatchesItsFormulaInternalAndDissipative2D) { matchesTheFormula<2>(); }
TEST(PairDamping, MatchesItsFormulaInternalAndDissipative3D) { matchesTheFormula<3>(); }
TEST(PairDamping, LeavesALinearVelocityFieldAlone2D) { leavesALinearFieldAlone<2>(); }
TEST(PairDamping, LeavesALinearVelocityFieldAlone3D) { leavesALinearFieldAlone<3>(); }
