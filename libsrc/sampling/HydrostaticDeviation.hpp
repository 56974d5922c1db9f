// mSPH: how far a resting fluid is from rest, as a time series: pressure
// noise in the interior and at the free surface, and the top speed.
//
//   surface z_s = the highest fluid particle + dx/2, depth d = z_s - (lowest fluid particle - dx/2)
//   deviation_a = p_a - rho0 |g| (z_s - z_a)           (z along -g)
//   interior: fluid particles deeper than 2h (the kernel support) below z_s
//             with no boundary particle within the support
//   surface:  fluid particles within 2h of z_s, no boundary particle within the support
// Written every writeInterval seconds, in Pa (normalise by rho0 |g| d) and m/s:
//   time  d  std_interior  max_interior  std_surface  max_surface  max|u|
// Meant for still-water tests of any tank shape with a flat free surface.
//
//   system/probesDict:
//     noise { type hydrostaticDeviation; writeInterval 0.01; }
#pragma once

#include "sampling/Probes.hpp"

namespace msph {

template <int dim>
class HydrostaticDeviation final : public FunctionObject<dim> {
public:
    HydrostaticDeviation(const typename FunctionObject<dim>::Context& context, const Dictionary& dict);
    void execute(const SolverView<dim>& view) override;
    bool due(double time, long) const override { return interval_.dueAt(time); }

private:
    SampleInterval interval_;
    SeriesFile file_;
};

}  // namespace msph
