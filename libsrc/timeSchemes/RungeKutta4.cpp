#include "timeSchemes/RungeKutta4.hpp"

#include "timeSchemes/RegisterScheme.hpp"

namespace msph {

template <int dim>
double RungeKutta4<dim>::step(TimeIntegrable<dim>& system, const std::function<double(const StepLimits&)>& deltaT) {
    ParticleSet<dim>& P = system.particles();
    const std::size_t n = P.size();
    x0_ = P.x;
    u0_ = P.u;
    rho0_ = P.rho;
    sumU_.assign(n, Vector<dim>::Zero());
    sumF_.assign(n, Vector<dim>::Zero());
    sumD_.assign(n, 0.0);
    double dt = 0;
    // stage k: rates at y^n + c_k dt k_{k-1}; y^{n+1} = y^n + dt sum_k b_k k_k
    constexpr double c[4] = {0, 0.5, 0.5, 1}, b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
    for (int k = 0; k < 4; ++k) {
        const PassOutput<dim>& r = system.evaluate();
        if (k == 0) dt = deltaT(r.limits);
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) {
            sumD_[a] += b[k] * r.drhodt[a];
            sumU_[a] += b[k] * r.U[a];
            sumF_[a] += b[k] * r.dudt[a];
        }
        if (k == 3) break;
        this->update(P, x0_, u0_, rho0_, c[k + 1] * dt, r);
        system.correct();
    }
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        P.rho[a] = rho0_[a] + dt * sumD_[a];
        if (P.type[a] != fluid) continue;
        P.x[a] = x0_[a] + dt * sumU_[a];
        P.u[a] = u0_[a] + dt * sumF_[a];
    }
    system.correct();
    return dt;
}

template class RungeKutta4<2>;
template class RungeKutta4<3>;

namespace {
const RegisterScheme<RungeKutta4> registration("rungeKutta4");
}

}  // namespace msph
