// mSPH: the function-object family (probes, gauges, ...): what they see, interface and selector (msphSampling registers them).
#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/NeighbourList.hpp"
#include "particles/SphSettings.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace msph {

//- What a function object sees after each step.
template <int dim>
struct SolverView {
    const ParticleSet<dim>& particles;
    const std::vector<double>& p;
    const NeighbourList<dim>& neighbours;
    const SphSettings<dim>& settings;
    double time;
    long step;
};

//- Run-time post-processing (probes, gauges, the surge front), configured in
//  system/probesDict; writes postProcessing/<name>/<startTime>/<file>.dat.
template <int dim>
class FunctionObject {
public:
    virtual ~FunctionObject() = default;
    virtual void execute(const SolverView<dim>& view) = 0;
    //- Whether execute would sample at this time and step: the solver prepares
    //  nothing for its function objects (neighbours, pressure) at a step where
    //  none is due. By default at every step.
    virtual bool due(double /*time*/, long /*step*/) const { return true; }

    struct Context {
        std::string name;           // the sub-dictionary's keyword
        std::string outputDir;      // postProcessing/<name>/<startTime>
        const SphSettings<dim>& settings;
        Vector<dim> domainMin, domainMax;  // where particles may be
        bool everyCall = false;     // sample at every execute (probeSample), whatever the interval
    };
    using Factory = std::function<std::unique_ptr<FunctionObject>(const Context&, const Dictionary& dict)>;
    static Registry<Factory>& table();

    //- One function object per sub-dictionary of `dict` (system/probesDict),
    //  writing under <caseDir>/postProcessing/<name>/<startName>.
    static std::vector<std::unique_ptr<FunctionObject>> New(const Dictionary& dict, const std::string& caseDir,
                                                            const std::string& startName, const Context& common);
};

extern template class FunctionObject<2>;
extern template class FunctionObject<3>;

}  // namespace msph
