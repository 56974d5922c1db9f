// mSPH: time schemes, a model family of their own (system/msphSchemes
// `timeScheme`). A scheme owns its stages: it asks the system for the rates
// at the current particle state as often as it needs, updates the state
// between stages, and keeps whatever it carries from one step to the next.
//
//   timeScheme  predictorCorrector;   // the paper's Eqs. 25-29 (explicit midpoint)
//   timeScheme  velocityVerlet;       // kick-drift-kick, neutral for undamped sound
//   timeScheme  rungeKutta4;          // classical RK4, damps sound as (omega dt)^6/144
//
// The step bound is the scheme's (maxDeltaT): by default
//   dt = CFL min( min_a h/(c_a + sigma_a), sqrt(h/max|F_a|) )       (Eq. 30)
//   dt <= 0.125 h^2 / max(nu + nu_t)                                 (viscous)
#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "interaction/InteractionPass.hpp"
#include "particles/ParticleIO.hpp"
#include "particles/ParticleSet.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace msph {

//- What a time scheme advances: the particle state and its right-hand side.
template <int dim>
class TimeIntegrable {
public:
    virtual ~TimeIntegrable() = default;
    virtual ParticleSet<dim>& particles() = 0;
    //- The rates at the current particle state (boundary pre-pass, equation
    //  of state, interaction passes). The reference stays valid until the
    //  next call. With Rates::continuity only d rho/dt and U are produced
    //  (bitwise as with Rates::all); du/dt and the limits are undefined.
    virtual const PassOutput<dim>& evaluate(Rates rates = Rates::all) = 0;
    //- After every update of the state: the boundary model's correction.
    virtual void correct() = 0;
};

template <int dim>
class TimeScheme {
public:
    virtual ~TimeScheme() = default;

    //- Advance one step. `deltaT` turns the bound from rates at state n
    //  (maxDeltaT) into the step taken (the solver shortens it to land on a
    //  write time). Returns the step taken.
    virtual double step(TimeIntegrable<dim>& system, const std::function<double(const StepLimits&)>& deltaT) = 0;

    //- The state was changed outside the scheme (density filter, restart):
    //  drop what was carried from the last step.
    virtual void stateChanged() {}
    //- The particles were reordered, new[i] = old[order[i]] (a shorter order: some were removed,
    //  domain { leaving escape; }): reorder what is carried.
    virtual void permute(const std::vector<std::size_t>& /*order*/) {}
    //- What the scheme carries to the next step (written with each time
    //  directory); nothing (an empty scheme name) by default.
    virtual CarriedState<dim> carried() const { return {}; }
    //- At a restart: take back what carried() gave, where the scheme name matches.
    virtual void restore(CarriedState<dim>&& /*state*/) {}

    //- The largest stable step for these rates (smoothing length h) at the scheme's CFL number.
    virtual double maxDeltaT(const StepLimits& limits, double h) const;
    double cfl() const { return cfl_; }

    using Factory = std::function<std::unique_ptr<TimeScheme>(const Dictionary& schemes)>;
    static Registry<Factory>& table();
    //- From msphSchemes' `timeScheme` (default predictorCorrector) and `CFL`
    //  (default 0.3, in (0, 1]).
    static std::unique_ptr<TimeScheme> New(const Dictionary& schemes);

private:
    double cfl_ = 0.3;

protected:
    //- rho = rho0 + f drho for every particle; x = x0 + f U and u = u0 + f dudt
    //  for fluid particles (boundary particles do not move).
    static void update(ParticleSet<dim>& P, const std::vector<Vector<dim>>& x0, const std::vector<Vector<dim>>& u0,
                       const std::vector<double>& rho0, double f, const PassOutput<dim>& rates);
};

extern template class TimeScheme<2>;
extern template class TimeScheme<3>;

}  // namespace msph
