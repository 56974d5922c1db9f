// mSPH: the classical fourth-order Runge-Kutta scheme, four evaluations per
// step. For an undamped oscillation |R|^2 = 1 - (omega dt)^6/72 + (omega dt)^8/576:
// it damps sound (stable for omega dt < 2.83) instead of amplifying it, so it
// may run at about twice the CFL number of the two-stage schemes.
//
//   system/msphSchemes:  timeScheme rungeKutta4;
#pragma once

#include "timeSchemes/TimeScheme.hpp"

namespace msph {

template <int dim>
class RungeKutta4 final : public TimeScheme<dim> {
public:
    double step(TimeIntegrable<dim>& system, const std::function<double(const StepLimits&)>& deltaT) override;

private:
    std::vector<Vector<dim>> x0_, u0_, sumU_, sumF_;
    std::vector<double> rho0_, sumD_;
};

}  // namespace msph
