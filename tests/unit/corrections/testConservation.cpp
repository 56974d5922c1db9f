// Momentum conservation of the pressure forces (Bonet & Lok 1999), and the
// variable smoothing length option, through the compiled passes.
#include "PassFixture.hpp"

#include <gtest/gtest.h>

using namespace msph;
using msph::test::Patch;

namespace {

struct Totals {
    double force, torque, scale;  // |sum m F|, |sum m x x F|, sum m |F| (for relative measures)
};

// A randomly perturbed patch, no gravity, no walls, at rest (so only the
// pressure forces act), with random pressures and densities.
using Momentum = SphSettings<2>::Momentum;

Totals pressureForceTotals(const std::string& model, const std::string& correction, Momentum momentum) {
    Patch<2> patch(14, 0.25, 11);
    patch.s.momentum = momentum;
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        patch.P.rho[a] = 1000 * (1 + 0.01 * u(gen));
        patch.p[a] = 2000 * (1 + u(gen));
    }
    auto pass = patch.pass(model, correction);
    patch.run(*pass);
    Vector<2> F = Vector<2>::Zero();
    double torque = 0, scale = 0;
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        const Vector<2> f = patch.P.m[a] * patch.dudt[a];
        F += f;
        torque += patch.P.x[a][0] * f[1] - patch.P.x[a][1] * f[0];
        scale += f.norm();
    }
    return {F.norm(), std::abs(torque), scale};
}

}  // namespace

TEST(MomentumConservation, StandardSPHPressureForces) {
    const Totals t = pressureForceTotals("artificial", "none", Momentum::consistent);
    EXPECT_LT(t.force, 1e-12 * t.scale);
    EXPECT_LT(t.torque, 1e-12 * t.scale * 0.14);  // 0.14 m: the patch size
}

TEST(MomentumConservation, CorrectedConservativeFormIsExact) {
    const Totals t = pressureForceTotals("laminarSPS", "completeness", Momentum::conservative);
    EXPECT_LT(t.force, 1e-12 * t.scale);
    EXPECT_LT(t.torque, 1e-12 * t.scale * 0.14);
}

TEST(MomentumConservation, CorrectedConsistentFormDrifts) {
    // NUMERICS.md: about 5% net force and 2% torque on such a patch.
    const Totals t = pressureForceTotals("laminarSPS", "completeness", Momentum::consistent);
    std::printf("consistent form: net force %.3g%%, torque %.3g%% of sum m|F| (x 0.14 m)\n", 100 * t.force / t.scale,
                100 * t.torque / (t.scale * 0.14));
    EXPECT_GT(t.force, 1e-3 * t.scale) << "the paper's form is not conservative";
}

TEST(MomentumConservation, StabilisedFormIsExact) {
    // The mean of the conservative form and standard SPH's: both halves are exact.
    const Totals t = pressureForceTotals("laminarSPS", "completeness", Momentum::stabilised);
    EXPECT_LT(t.force, 1e-12 * t.scale);
    EXPECT_LT(t.torque, 1e-12 * t.scale * 0.14);
}

TEST(VariableSmoothingLength, MatchesConstantHAtTheSameDensity) {
    // Every particle at 0.9 rho0: h_a = h0 (1/0.9)^(1/2) for all, so the
    // variable-h pass must equal a constant-h pass at that h, with every
    // neighbour listed for the larger support.
    for (const std::string correction : {"none", "completeness"}) {
        Patch<2> variable(12, 0.2, 3), fixed(12, 0.2, 3);
        const double h1 = variable.s.h * std::sqrt(1 / 0.9);
        variable.s.variableH = true;
        fixed.s.h = h1;
        fixed.s.eta2 = 0.01 * h1 * h1;
        for (Patch<2>* patch : {&variable, &fixed}) {
            for (std::size_t a = 0; a < patch->P.size(); ++a) {
                patch->P.rho[a] = 900;
                patch->P.u[a] = Vector<2>(std::sin(31.0 * a), std::cos(17.0 * a));
                patch->p[a] = 100.0 * std::sin(7.0 * a);
            }
            patch->neighbours.build(patch->P, 2 * h1);
        }
        auto pv = variable.pass("laminarSPS", correction);
        auto pf = fixed.pass("laminarSPS", correction);
        const auto ov = variable.run(*pv);
        const auto of = fixed.run(*pf);
        for (std::size_t a = 0; a < variable.P.size(); ++a) {
            EXPECT_NEAR(variable.drho[a], fixed.drho[a], 1e-9 * (1 + std::abs(fixed.drho[a]))) << correction;
            EXPECT_LT((variable.dudt[a] - fixed.dudt[a]).norm(), 1e-9 * (1 + fixed.dudt[a].norm())) << correction;
        }
        EXPECT_NEAR(ov.limits.dtCFL, of.limits.dtCFL, 1e-12);
    }
}

namespace {

// The power balance of the pressure forces against the continuity equation
// (what keeps an inviscid run's total energy constant): with no viscosity,
// no XSPH and uniform density, the kinetic power of the pressure forces,
// sum_a m_a u_a . du_a/dt, must equal minus the internal one,
// sum_a m_a (p_a / rho_a^2) drho_a/dt. Returns (their sum, sum of |terms|).
// The stabilised form (the mean of the conservative corrected force and
// standard SPH's) with the corrected gradient in continuity is not exact:
// half its force is the plain gradient's, whose work the corrected
// continuity does not store (doc/accuracy.md, "Where mSPH-T-K's energy goes").
std::pair<double, double> pressurePowerBalance(const std::string& correction, Momentum momentum) {
    Patch<2> patch(14, 0.25, 7);
    patch.s.momentum = momentum;
    patch.s.xsphEpsilon = 0;
    std::mt19937 gen(9);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        patch.P.u[a] = Vector<2>(u(gen), u(gen));
        patch.p[a] = 2000 * (1 + u(gen));
    }
    auto pass = patch.pass("laminar", correction, "laminarCoeffs { nu 0; }");
    patch.run(*pass);
    double sum = 0, scale = 0;
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        const double rho_a = patch.P.rho[a], m_a = patch.P.m[a];
        const double kinetic = m_a * patch.P.u[a].dot(patch.dudt[a]);
        const double internal = m_a * patch.p[a] / (rho_a * rho_a) * patch.drho[a];
        sum += kinetic + internal;
        scale += std::abs(kinetic) + std::abs(internal);
    }
    return {sum, scale};
}

}  // namespace

TEST(EnergyConservation, PressureWorkBalancesContinuity) {
    for (const auto& [correction, momentum] :
         {std::pair{std::string("none"), Momentum::consistent}, std::pair{std::string("completeness"), Momentum::conservative}}) {
        const auto [sum, scale] = pressurePowerBalance(correction, momentum);
        std::printf("%s/%d: power imbalance %.3g of %.3g\n", correction.c_str(), int(momentum), sum, scale);
        EXPECT_LT(std::abs(sum), 1e-12 * scale) << correction << " " << int(momentum);
    }
}

TEST(EnergyConservation, StabilisedFormLeavesAnImbalance) {
    // 6e-4 of the terms on this patch (continuity with the same mean of gradients makes it exact:
    // tried and not kept, README.md)
    const auto [sum, scale] = pressurePowerBalance("completeness", Momentum::stabilised);
    std::printf("stabilised form: power imbalance %.3g of %.3g\n", sum, scale);
    EXPECT_GT(std::abs(sum), 1e-5 * scale);
    EXPECT_LT(std::abs(sum), 1e-2 * scale);
}
