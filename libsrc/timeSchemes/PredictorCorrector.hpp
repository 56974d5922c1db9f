// mSPH: the paper's predictor-corrector (Eqs. 25-29), an explicit midpoint rule
//   y* = y^n + dt/2 f(y^n),   y^{n+1} = y^n + dt f(y*)
// with dt from the rates at state n. Two evaluations per step, second order.
// It multiplies an undamped oscillation of frequency omega by
//   |R| = sqrt(1 + (omega dt)^4 / 4)  ~  1 + (omega dt)^4 / 8   per step,
// so sound grows unless a viscosity damps it (NUMERICS.md).
//
//   system/msphSchemes:  timeScheme predictorCorrector;
#pragma once

#include "timeSchemes/TimeScheme.hpp"

namespace msph {

template <int dim>
class PredictorCorrector final : public TimeScheme<dim> {
public:
    double step(TimeIntegrable<dim>& system, const std::function<double(const StepLimits&)>& deltaT) override;

private:
    std::vector<Vector<dim>> x0_, u0_;
    std::vector<double> rho0_;
};

}  // namespace msph
