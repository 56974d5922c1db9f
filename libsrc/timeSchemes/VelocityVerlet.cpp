#include "timeSchemes/VelocityVerlet.hpp"

#include "timeSchemes/RegisterScheme.hpp"

namespace msph {

template <int dim>
void VelocityVerlet<dim>::carry(const PassOutput<dim>& r, double dt) {
    F_ = r.dudt;
    D_ = r.drhodt;
    U_ = r.U;
    // r was evaluated at u^{n+1/2}; the transport velocity at n+1 differs by
    // the last kick (XSPH's smoothing sum changes at O(dt) only).
    for (std::size_t a = 0; a < U_.size(); ++a) U_[a] += 0.5 * dt * F_[a];
    limits_ = r.limits;
    carried_ = true;
}

template <int dim>
double VelocityVerlet<dim>::step(TimeIntegrable<dim>& system, const std::function<double(const StepLimits&)>& deltaT) {
    ParticleSet<dim>& P = system.particles();
    const std::size_t n = P.size();
    if (!carried_) carry(system.evaluate(), 0);
    const double dt = deltaT(limits_);
    x0_ = P.x;
    rho0_ = P.rho;

#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        P.rho[a] = rho0_[a] + 0.5 * dt * D_[a];
        if (P.type[a] != fluid) continue;
        P.u[a] += 0.5 * dt * F_[a];
        P.x[a] = x0_[a] + 0.5 * dt * U_[a];
    }
    system.correct();
    const PassOutput<dim>& drift = system.evaluate(Rates::continuity);  // D*, U* only: F comes at n+1
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        P.rho[a] = rho0_[a] + dt * drift.drhodt[a];
        if (P.type[a] == fluid) P.x[a] = x0_[a] + dt * drift.U[a];
    }
    system.correct();
    const PassOutput<dim>& kick = system.evaluate();
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a)
        if (P.type[a] == fluid) P.u[a] += 0.5 * dt * kick.dudt[a];
    system.correct();
    carry(kick, dt);
    return dt;
}

template <int dim>
void VelocityVerlet<dim>::permute(const std::vector<std::size_t>& order) {
    if (!carried_) return;
    ParticleSet<dim>::permuteField(F_, order);
    ParticleSet<dim>::permuteField(U_, order);
    ParticleSet<dim>::permuteField(D_, order);
}

template <int dim>
CarriedState<dim> VelocityVerlet<dim>::carried() const {
    CarriedState<dim> c;
    if (!carried_) return c;
    c.scheme = "velocityVerlet";
    c.vectors = {{"dUdt", F_}, {"Utransport", U_}};
    c.scalars = {{"drhodt", D_}};
    c.values = {{"dtCFL", limits_.dtCFL}, {"maxForce", limits_.maxForce}, {"maxViscosity", limits_.maxViscosity}};
    return c;
}

template <int dim>
void VelocityVerlet<dim>::restore(CarriedState<dim>&& c) {
    if (c.scheme != "velocityVerlet" || !c.vectors.count("dUdt") || !c.vectors.count("Utransport") || !c.scalars.count("drhodt"))
        return;  // another scheme's state, or none: evaluate afresh
    F_ = std::move(c.vectors["dUdt"]);
    U_ = std::move(c.vectors["Utransport"]);
    D_ = std::move(c.scalars["drhodt"]);
    limits_ = {c.values["dtCFL"], c.values["maxForce"], c.values["maxViscosity"]};
    carried_ = true;
}

template class VelocityVerlet<2>;
template class VelocityVerlet<3>;

namespace {
const RegisterScheme<VelocityVerlet> registration("velocityVerlet");
}

}  // namespace msph
