#include "timeSchemes/PredictorCorrector.hpp"

#include "timeSchemes/RegisterScheme.hpp"

namespace msph {

template <int dim>
double PredictorCorrector<dim>::step(TimeIntegrable<dim>& system,
                                     const std::function<double(const StepLimits&)>& deltaT) {
    ParticleSet<dim>& P = system.particles();
    x0_ = P.x;
    u0_ = P.u;
    rho0_ = P.rho;
    const PassOutput<dim>& stage1 = system.evaluate();  // at state n
    const double dt = deltaT(stage1.limits);
    this->update(P, x0_, u0_, rho0_, 0.5 * dt, stage1);
    system.correct();
    this->update(P, x0_, u0_, rho0_, dt, system.evaluate());  // stage 2 at the mid-point
    system.correct();
    return dt;
}

template class PredictorCorrector<2>;
template class PredictorCorrector<3>;

namespace {
const RegisterScheme<PredictorCorrector> registration("predictorCorrector");
}

}  // namespace msph
