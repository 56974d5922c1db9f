// probeSample: the function objects of system/probesDict (probes, gauges, surgeFront,
// hydrostaticDeviation, energy) run after the run on the written time directories, through the
// same code msphFoam runs them with (OpenFOAM's postProcess).
//   -latestTime        only the last time
//   -time 0.1          one time, or a list/range: '0.1,0.2' or '0.05:0.15'
//   -dict FILE         another dictionary of function objects (default system/probesDict)
// Writes postProcessing/<name>/<first time sampled>/..., one row per time.
#include "core/Application.hpp"
#include "core/Libraries.hpp"
#include "core/Time.hpp"
#include "particles/CaseSettings.hpp"
#include "particles/ParticleIO.hpp"

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace msph {
namespace {

template <int dim>
int sample(const Arguments& args, const std::vector<std::string>& all, const std::vector<std::string>& times) {
    const Dictionary schemes = Dictionary::read(args.path("system/msphSchemes"));
    const SphSettings<dim> s = readSphSettings<dim>(args.caseDir, schemes);
    TimeState first;
    const auto [domainMin, domainMax] = caseDomain(schemes, readTimeDirectory<dim>(args.caseDir, all.front(), first));

    const std::string dictFile = args.has("dict") ? args.get<std::string>("dict") : args.path("system/probesDict");
    if (!fs::exists(dictFile)) throw FatalError("command line: -dict: no such file '" + dictFile + "'");
    const typename FunctionObject<dim>::Context common{"", "", s, domainMin, domainMax, true};
    const auto functions = FunctionObject<dim>::New(Dictionary::read(dictFile), args.caseDir, times.front(), common);
    if (functions.empty()) fatalInput(dictFile, 0, "", "no function objects to run");

    for (const std::string& t : times) {
        TimeState state;
        std::vector<double> p;
        const ParticleSet<dim> P = readTimeDirectory<dim>(args.caseDir, t, state, &p);
        if (p.size() != P.size()) {  // no p written: from the equation of state
            p.resize(P.size());
            for (std::size_t a = 0; a < P.size(); ++a) p[a] = s.eos.pressure(P.rho[a]);
        }
        NeighbourList<dim> neighbours;
        neighbours.build(P, s.support * s.h);
        const SolverView<dim> view{P, p, neighbours, s, state.time, state.step};
        for (auto& f : functions) f->execute(view);
        std::cout << "Time " << t << ": sampled " << functions.size() << " function object(s)\n";
    }
    return 0;
}

int run(const Arguments& args) {
    const auto all = Time::timeDirectories(args.caseDir);
    const auto times = selectTimes(all, args);
    if (times.empty()) throw FatalError("command line: -time: selects no time directory");
    return readDimension(args.caseDir, times.front()) == 2 ? sample<2>(args, all, times) : sample<3>(args, all, times);
}

}  // namespace
}  // namespace msph

int main(int argc, char** argv) {
    msph::Application app("probeSample",
                          "Runs the function objects of system/probesDict (probes, gauges, surgeFront, hydrostaticDeviation, energy) on written times.");
    app.addTimeOptions();
    app.addOptions()("dict", boost::program_options::value<std::string>(), "function-object dictionary (default system/probesDict)");
    return app.run([&] {
        msph::Arguments args;
        if (!app.parse(argc, argv, args)) return 0;
        app.openCase(args);
        return msph::run(args);
    });
}
