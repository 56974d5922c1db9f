// mSPH: kick-drift-kick velocity Verlet, neutral for undamped oscillations.
// Density and position are the "drift" variables, velocity the "kick" one:
//   u^{n+1/2} = u^n + dt/2 F^n                                    (kick)
//   rates at x^n + dt/2 U^n, rho^n + dt/2 D^n, u^{n+1/2}:  D*, U*
//   rho^{n+1} = rho^n + dt D*,  x^{n+1} = x^n + dt U*             (drift)
//   rates at x^{n+1}, rho^{n+1}, u^{n+1/2}:  F^{n+1}
//   u^{n+1} = u^{n+1/2} + dt/2 F^{n+1}                            (kick)
// so continuity sees the half-step velocity. F^{n+1} (and the D, U of that
// evaluation) is carried to the next step: two evaluations per step, the
// first of continuity alone (Rates::continuity: no SPS stress, pressure or
// viscous terms; 2026-12-20, doc/speed.md). For
// linear acoustics (D from u, F from rho) this is Stoermer-Verlet: |R| = 1
// for omega dt < 2. Second order where F depends on x and rho; the viscous
// part of F, taken at u^{n+1/2}, is first order. A "symplectic" scheme that
// advances rho and u half a step from state n and then a full step with the
// mid-point rates is the midpoint rule again for acoustics: this is not it.
// After a density filter, F^n is evaluated afresh; at a restart it is read
// back from the time directory (uniform/timeScheme), so the continued run is
// bitwise the uninterrupted one.
//
//   system/msphSchemes:  timeScheme velocityVerlet;
#pragma once

#include "timeSchemes/TimeScheme.hpp"

namespace msph {

template <int dim>
class VelocityVerlet final : public TimeScheme<dim> {
public:
    double step(TimeIntegrable<dim>& system, const std::function<double(const StepLimits&)>& deltaT) override;
    void stateChanged() override { carried_ = false; }
    void permute(const std::vector<std::size_t>& order) override;
    CarriedState<dim> carried() const override;
    void restore(CarriedState<dim>&& state) override;

private:
    void carry(const PassOutput<dim>& rates, double dt);

    bool carried_ = false;
    std::vector<Vector<dim>> F_, U_;  // at state n: acceleration, transport velocity
    std::vector<double> D_;           // and drho/dt
    StepLimits limits_;
    std::vector<Vector<dim>> x0_;
    std::vector<double> rho0_;
};

}  // namespace msph
