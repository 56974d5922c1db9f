// mSPH: water height along vertical lines.
//
//   height = the distance, along -g, from the gauge location (the foot of its
//            line) to the highest point of the line where the fluid fraction
//            alpha(x) = sum_(b fluid) V_b W(x - x_b) is at least 0.5
// alpha is 1 inside the fluid and about 0.5 on a flat free surface (the top
// particle plus dx/2), so a still surface reads its depth; a line with no
// fluid reads 0 (and the log says so once). The point is found by stepping
// down from above the highest fluid particle in steps of h/4, then bisecting.
//
//   system/probesDict:
//     levels
//     {
//         type            gauges;
//         gaugeLocations  ((0.3 0) (0.865 0));   // the foot of each line
//         writeInterval   1e-3;                  // [s]; 0 (default): every step
//     }
// writes postProcessing/<name>/<startTime>/height [m], one column per gauge.
#pragma once

#include "sampling/Probes.hpp"

namespace msph {

template <int dim>
class Gauges final : public FunctionObject<dim> {
public:
    Gauges(const typename FunctionObject<dim>::Context& context, const Dictionary& dict);
    void execute(const SolverView<dim>& view) override;

    //- The height at one gauge location for a state (also used by tests).
    static double height(const SolverView<dim>& view, const PointSampler<dim>& sampler, const Vector<dim>& foot);

private:
    std::string name_;
    PointSampler<dim> sampler_;
    SampleInterval interval_;
    std::vector<Vector<dim>> locations_;
    std::unique_ptr<SampleFile> file_;
    std::vector<bool> warned_;
};

}  // namespace msph
