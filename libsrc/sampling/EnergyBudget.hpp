// mSPH: the energy of the fluid as a time series, to see where a method's
// energy goes (a violent flow's kinetic energy into sound, sound into heat).
//
//   kinetic   K = sum_a 1/2 m_a |u_a|^2
//   potential V = -sum_a m_a g . x_a            (zero at the origin)
//   internal  I = sum_a m_a e(rho_a),  e(rho) = int_rho0^rho P / rho'^2 drho'  (Tait: TaitEquation::internalEnergy)
//   total     E = K + V + I,  and E - E(first sample of this run: each start writes its own directory)
// over fluid particles (fixed walls store nothing that returns to the flow),
// in J (per metre of span in 2D), every writeInterval seconds. For inviscid
// pressure forces with the plain gradient or the conservative corrected form,
// E changes only by the time scheme's error; viscosity, density diffusion and
// the re-initialisation take energy out. I is where acoustic noise shows:
// at rest it holds the hydrostatic compression.
//
//   system/probesDict:
//     energy { type energy; writeInterval 0.01; }
#pragma once

#include "sampling/Probes.hpp"

namespace msph {

template <int dim>
class EnergyBudget final : public FunctionObject<dim> {
public:
    EnergyBudget(const typename FunctionObject<dim>::Context& context, const Dictionary& dict);
    void execute(const SolverView<dim>& view) override;
    bool due(double time, long) const override { return interval_.dueAt(time); }

    struct Energies {
        double kinetic = 0, potential = 0, internal = 0;
        double total() const { return kinetic + potential + internal; }
    };
    //- The energies of a state.
    static Energies of(const SolverView<dim>& view);

private:
    SampleInterval interval_;
    SeriesFile file_;
    double first_ = 0;
    bool sampled_ = false;
};

}  // namespace msph
