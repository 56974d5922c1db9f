// msphFoam: weakly compressible SPH solver for free-surface flows.
// Reads system/{controlDict,msphSchemes,blockParticlesDict,probesDict} and
// constant/{physicalProperties,turbulenceProperties}, starts from the
// startTime (or latestTime) directory, writes time directories.
#include "SphSolver.hpp"

#include "core/Application.hpp"
#include "particles/ParticleIO.hpp"

#include <cstdlib>

int main(int argc, char** argv) {
    msph::Application::tuneOpenMP(argv);
    msph::Application app("msphFoam", "Weakly compressible SPH solver (mSPH): runs the case from its start time to endTime.");
    return app.run([&] {
        msph::Arguments args;
        if (!app.parse(argc, argv, args)) return 0;
        const msph::Dictionary controlDict = app.openCase(args);
        const msph::Time probe(controlDict, args.caseDir);
        const int dim = msph::readDimension(args.caseDir, probe.startName());
        const bool tune = !std::getenv("OMP_NUM_THREADS");  // a count the user set is kept
        if (dim == 2) {
            msph::SphSolver<2> solver(args.caseDir, controlDict);
            if (tune) solver.tuneThreads();
            solver.run();
        } else {
            msph::SphSolver<3> solver(args.caseDir, controlDict);
            if (tune) solver.tuneThreads();
            solver.run();
        }
        return 0;
    });
}
