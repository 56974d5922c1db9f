// Time schemes on problems with known answers, through the same
// TimeIntegrable interface the solver implements.
//  - Undamped linear oscillation in the form of linear acoustics,
//      d rho/dt = omega u_x,   d u_x/dt = -omega (rho - rho0)
//    (continuity from the velocity, momentum from the density): the growth
//    of its amplitude per step is the scheme's |R(i omega dt)|:
//      predictorCorrector  sqrt(1 + z^4/4)            (z = omega dt)
//      rungeKutta4         sqrt(1 - z^6/72 + z^8/576)
//      velocityVerlet      1 (eigenvalues on the unit circle for z < 2)
//  - A smooth nonlinear problem coupling x, u and rho: the error at t = 1
//    falls as dt^2 (dt^4 for RK4).
#include "timeSchemes/TimeScheme.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace msph;

namespace {

// One fluid particle; `rhs` fills the rates from its state.
class OneParticle final : public TimeIntegrable<2> {
public:
    std::function<void(const ParticleSet<2>&, PassOutput<2>&)> rhs;
    ParticleSet<2> P;
    std::vector<double> D{0};
    std::vector<Vector<2>> F{Vector<2>::Zero()}, U{Vector<2>::Zero()};
    PassOutput<2> out{D, F, U, StepLimits{}, 0};
    long evaluations = 0;

    ParticleSet<2>& particles() override { return P; }
    const PassOutput<2>& evaluate(Rates rates = Rates::all) override {
        ++evaluations;
        rhs(P, out);
        if (rates == Rates::continuity) {  // what such an evaluation leaves undefined: a scheme must not use it
            const double nan = std::numeric_limits<double>::quiet_NaN();
            for (auto& F_a : out.dudt) F_a.setConstant(nan);
            out.limits = StepLimits{nan, nan, nan};
        }
        return out;
    }
    void correct() override {}
};

std::unique_ptr<TimeScheme<2>> scheme(const std::string& name) {
    return TimeScheme<2>::New(Dictionary::parse("timeScheme " + name + ";", "msphSchemes"));
}

const double rho0 = 1000;

// Amplitude of the acoustic oscillation after `steps` steps of z = omega dt.
double acousticAmplitude(const std::string& name, double z, long steps, OneParticle* used = nullptr) {
    OneParticle sys;
    const double omega = 1;
    sys.P.add(Vector<2>::Zero(), Vector<2>(1, 0), rho0, 1, fluid);
    sys.rhs = [&](const ParticleSet<2>& P, PassOutput<2>& r) {
        r.drhodt[0] = omega * P.u[0][0];
        r.dudt[0] = Vector<2>(-omega * (P.rho[0] - rho0), 0);
        r.U[0] = P.u[0];
        r.limits = StepLimits{1, 0, 0};
    };
    auto s = scheme(name);
    for (long i = 0; i < steps; ++i) s->step(sys, [&](const StepLimits&) { return z / omega; });
    if (used) used->evaluations = sys.evaluations;
    return std::hypot(sys.P.rho[0] - rho0, sys.P.u[0][0]);
}

}  // namespace

TEST(TimeSchemes, PredictorCorrectorAmplifiesSoundAsAnalysed) {
    for (double z : {0.3, 0.6}) {
        const long steps = 2000;
        const double growth = std::pow(acousticAmplitude("predictorCorrector", z, steps), 1.0 / steps);
        const double expected = std::sqrt(1 + std::pow(z, 4) / 4);
        std::printf("predictorCorrector z = %.2f: growth per step %.8f, analysis %.8f\n", z, growth, expected);
        EXPECT_NEAR(growth, expected, 1e-12);
        EXPECT_GT(growth, 1.0);
    }
}

TEST(TimeSchemes, RungeKutta4DampsSoundAsAnalysed) {
    // few enough steps that rho - rho0 stays far above round-off of rho ~ 1000
    for (auto [z, steps] : {std::pair{0.6, 2000L}, std::pair{1.2, 100L}}) {
        const double growth = std::pow(acousticAmplitude("rungeKutta4", z, steps), 1.0 / steps);
        const double expected = std::sqrt(1 - std::pow(z, 6) / 72 + std::pow(z, 8) / 576);
        std::printf("rungeKutta4 z = %.2f: growth per step %.10f, analysis %.10f\n", z, growth, expected);
        EXPECT_NEAR(growth, expected, 1e-12);
        EXPECT_LT(growth, 1.0);
    }
}

TEST(TimeSchemes, VelocityVerletIsNeutralForSound) {
    // Stoermer-Verlet's one-step matrix has determinant 1 and trace 2 - z^2:
    // the amplitude oscillates within O(z^2) of its start but never grows.
    // The midpoint rule would have grown it by (1 + z^4/4)^(n/2) = 1.5e4 at
    // z = 0.6 over these 20000 steps.
    const double z = 0.6;
    OneParticle counted;
    double largest = 0;
    for (long steps : {19000L, 19500L, 20000L}) largest = std::max(largest, acousticAmplitude("velocityVerlet", z, steps, &counted));
    std::printf("velocityVerlet z = %.2f: amplitude after 2e4 steps %.6f (start 1), %ld evaluations for 20000 steps\n", z,
                largest, counted.evaluations);
    EXPECT_LT(largest, 1 + z * z / 4);
    EXPECT_GT(largest, 1 - z * z / 4);
    // Two evaluations per step, plus the first step's rates at state n.
    EXPECT_EQ(counted.evaluations, 2 * 20000 + 1);
    // Beyond z = 2 it is unstable, as the analysis says.
    EXPECT_GT(acousticAmplitude("velocityVerlet", 2.1, 200), 1e3);
}

namespace {

// x' = U = u,  u' = -(rho/rho0) x,  rho' = -0.5 rho (x . u): smooth, all coupled.
double smoothProblemError(const std::string& name, int stepsPerUnit) {
    auto solve = [&](int n, const std::string& which) {
        OneParticle sys;
        sys.P.add(Vector<2>(1, 0), Vector<2>(0, 1.2), rho0, 1, fluid);
        sys.rhs = [](const ParticleSet<2>& P, PassOutput<2>& r) {
            r.U[0] = P.u[0];
            r.dudt[0] = -(P.rho[0] / rho0) * P.x[0];
            r.drhodt[0] = -0.5 * P.rho[0] * P.x[0].dot(P.u[0]);
            r.limits = StepLimits{1, 0, 0};
        };
        auto s = scheme(which);
        for (int i = 0; i < n; ++i) s->step(sys, [&](const StepLimits&) { return 1.0 / n; });
        return std::array<double, 5>{sys.P.x[0][0], sys.P.x[0][1], sys.P.u[0][0], sys.P.u[0][1], sys.P.rho[0] / rho0};
    };
    static const auto reference = solve(20000, "rungeKutta4");
    const auto y = solve(stepsPerUnit, name);
    double e = 0;
    for (int i = 0; i < 5; ++i) e = std::max(e, std::abs(y[i] - reference[i]));
    return e;
}

}  // namespace

TEST(TimeSchemes, ConvergeAtTheirOrder) {
    for (const auto& [name, order] : std::vector<std::pair<std::string, double>>{
             {"predictorCorrector", 2}, {"velocityVerlet", 2}, {"rungeKutta4", 4}}) {
        const double e1 = smoothProblemError(name, 40), e2 = smoothProblemError(name, 80);
        const double measured = std::log2(e1 / e2);
        std::printf("%s: error %.3e at dt = 1/40, %.3e at 1/80, order %.2f\n", name.c_str(), e1, e2, measured);
        EXPECT_NEAR(measured, order, 0.15);
    }
}

TEST(TimeSchemes, ViscousBoundLimitsTheStep) {
    auto s = scheme("predictorCorrector");
    const double h = 0.01;
    // acoustic bound CFL h/c = 0.3 * 1e-3; viscous 0.125 h^2/nu = 1.25e-4 for nu = 0.1
    EXPECT_DOUBLE_EQ(s->cfl(), 0.3);  // the default
    EXPECT_DOUBLE_EQ(s->maxDeltaT(StepLimits{0.01 / 10, 0, 0}, h), 0.3 * 1e-3);
    EXPECT_DOUBLE_EQ(s->maxDeltaT(StepLimits{0.01 / 10, 0, 0.1}, h), 0.125 * h * h / 0.1);
}

TEST(TimeSchemes, UnknownSchemeNamesFileLineAndValidOnes) {
    try {
        TimeScheme<2>::New(Dictionary::parse("CFL 0.3;\ntimeScheme leapFrog;", "system/msphSchemes"));
        FAIL() << "no error";
    } catch (const FatalError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("system/msphSchemes:2: timeScheme: unknown time scheme 'leapFrog'"), std::string::npos) << m;
        EXPECT_NE(m.find("predictorCorrector rungeKutta4 velocityVerlet"), std::string::npos) << m;
    }
}
