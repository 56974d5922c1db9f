// mSPH: water height along vertical lines.
//
//   height = the distance, along -g, from the gauge location (the foot of its
//            line) to the highest point of the line where the fluid fraction
//            alpha(x) = sum_(b fluid) V_b W(x - x_b) is at least 0.5
// alpha is 1 inside the fluid and about 0.5 on a flat free surface (the top
// particle plus dx/2), so a still surface reads its depth; a line with no
// fluid reads 0 (and the log says so once). The point is found by stepping
// down from above the highest fluid particle in steps of h/4, then bisecting.
// method integral (OpenFOAM's interfaceHeight, a wire gauge) instead:
//   height = integral of alpha along the line, from R = 2h below its foot upwards
// the fluid's depth on the line, each sheet or drop above it counted by its
// thickness rather than its height; from R below the foot so that the
// kernel's spill of the fluid into the floor is counted, which makes it the
// depth above the foot for a foot on the floor (fluid below a foot within R
// would be counted too). Trapezoidal rule in steps of h/8.
//
//   system/probesDict:
//     levels
//     {
//         type            gauges;
//         gaugeLocations  ((0.3 0) (0.865 0));   // the foot of each line
//         method          highest;               // highest (default) | integral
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
    bool due(double time, long) const override { return interval_.dueAt(time); }

    enum class Method { highest, integral };

    //- The height at one gauge location for a state (also used by tests).
    static double height(const SolverView<dim>& view, const PointSampler<dim>& sampler, const Vector<dim>& foot,
                         Method method = Method::highest);

private:
    Method method_ = Method::highest;
    std::string name_;
    PointSampler<dim> sampler_;
    SampleInterval interval_;
    std::vector<Vector<dim>> locations_;
    std::unique_ptr<SampleFile> file_;
    std::vector<bool> warned_;
};

}  // namespace msph
