// mSPH: pressure (and any particle field) at points, OpenFOAM's `probes`.
//
//   p, rho, U   Shepard interpolation of the fluid particles (PointSampler)
//               at the sampling point, at the end of a step (p from rho^{n+1})
//   pWall       the pressure the wall model carries: Shepard interpolation at
//               the probe location x of the boundary particles' p_w + rho_w g . (x - x_w)
//               (each brought hydrostatically from its own depth to x)
// A probe on a wall face (boundary particles within its support) samples the
// fluid at the point moved into the fluid along the wall normal by `offset`
// (default h), as DualSPHysics' MeasureTool points and GPUSPH's test points
// are placed; the log lists each sampling point. The normal is `normal`
// where given (sensors on one wall: give it, since near a corner the
// estimate below tilts towards the other wall), else estimated as
// -sum_(b boundary) V_b grad W, normalised. A probe whose sampling point has
// a fluid fraction sum_(b fluid) V_b W below `minFluidFraction` (default
// 0.5, the -kclimit:0.5 DualSPHysics' dam-break example gives MeasureTool;
// 0 keeps any fluid) writes nan for p, rho and U: a lone spray particle
// near a sensor is not a pressure reading (measured: one ahead of the front
// read +5900 then -8700 Pa at a wall in tutorials/damBreakWall2D). The log
// says so once per probe.
//
//   system/probesDict:
//     wallPressure
//     {
//         type            probes;
//         fields          (p pWall);          // any of p rho U pWall
//         probeLocations  ((1.61 0.003) (1.61 0.015));
//         writeInterval   1e-4;               // [s]; 0 (default): every step
//         offset          0.0075;             // [m]; default h
//         normal          (-1 0);             // into the fluid; default: estimated
//         minFluidFraction 0.5;               // below it p, rho, U are nan (default 0.5)
//     }
// writes postProcessing/<name>/<startTime>/<field>, one column per probe.
#pragma once

#include "sampling/PointSampler.hpp"
#include "sampling/SampleFile.hpp"

#include <memory>
#include <vector>

namespace msph {

//- Registers a function object for both dimensions from its own source file.
template <template <int> class FO>
struct RegisterFunctionObject {
    explicit RegisterFunctionObject(const std::string& name) {
        add<2>(name);
        add<3>(name);
    }
    template <int dim>
    static void add(const std::string& name) {
        FunctionObject<dim>::table().add(name, [](const typename FunctionObject<dim>::Context& c, const Dictionary& d) {
            return std::make_unique<FO<dim>>(c, d);
        });
    }
};

//- The points of a list entry, each inside the domain (else an error naming
//  file, line and key), at least one.
template <int dim>
std::vector<Vector<dim>> readLocations(const Dictionary& dict, const std::string& key,
                                       const typename FunctionObject<dim>::Context& context);

//- When a sampling function object is due: every `writeInterval` seconds
//  (at the first step at or after each multiple), or every call.
class SampleInterval {
public:
    SampleInterval(const Dictionary& dict, bool everyCall);
    //- Whether it is due (without moving on to the next time).
    bool dueAt(double time) const;
    //- Whether it is due; if so the next time is the next multiple.
    bool due(double time);

private:
    double interval_ = 0, next_ = -1e300;
    bool everyCall_;
};

template <int dim>
class Probes final : public FunctionObject<dim> {
public:
    Probes(const typename FunctionObject<dim>::Context& context, const Dictionary& dict);
    void execute(const SolverView<dim>& view) override;
    bool due(double time, long) const override { return interval_.dueAt(time); }

private:
    std::string name_;
    PointSampler<dim> sampler_;
    SampleInterval interval_;
    std::vector<Vector<dim>> locations_, sampling_;
    std::vector<std::string> fields_;
    std::vector<std::unique_ptr<SampleFile>> files_;
    std::vector<bool> warned_;
    double offset_, minFraction_;
    Vector<dim> normal_ = Vector<dim>::Zero();  // given, or zero: estimate
};

}  // namespace msph
