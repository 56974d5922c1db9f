// One whole step of msphFoam's time loop (SphSolver::advance: the neighbour
// list rebuilt when its skin is used up, the time scheme's stages with the
// boundary pre-pass and the equation of state, the density filter, the health
// check), on a dam break from its release, for the four methods' settings as
// tutorials/damBreak2D/<method> has them (system/msphSchemes,
// constant/turbulenceProperties copied from there), about 1e4, 1e5 and 1e6
// particles, 2D and 3D; `<method>/velocityVerlet` the same with
// `timeScheme velocityVerlet;` (the wall tutorials' scheme) in place of the
// tutorial's predictor-corrector:
//   2D: the tutorial's column (a wide, 2a high, a = 0.05715 m) in its tank
//       (8a x 4a, 2 wall layers), dx = a / k;
//   3D: a 0.6 m cube of water in a 1.6 x 0.6 x 1.0 m tank (tests/bench/damBreak3D),
//       dx = 0.6 m / k.
// The column starts with the speed sqrt(2 g H) towards the far wall (H its
// height; a dam break's front runs at about 2 sqrt(g H)), so that the
// neighbour list is used up and rebuilt as often as in the collapse's full
// flow (builds per step is a counter), not only in the first microseconds of
// a fine case at rest. The case is written to a temporary directory and set
// up once by blockParticles; the repetitions go on from where the one before
// stopped.
// Counters: particles (fluid and boundary), particle-steps per second,
// neighbour-list builds per step, the simulated time reached.
// Real time, median of 5 repetitions; threads from OMP_NUM_THREADS.
#include "SphSolver.hpp"

#include "core/Dictionary.hpp"
#include "core/Libraries.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <sstream>
#include <string>

#include <unistd.h>

using namespace msph;
namespace fs = std::filesystem;

namespace {

//- The one case set up at a time (a 3D case of 1e6 particles holds about 1 GB).
struct CachedCase {
    std::string key;
    fs::path dir;
    virtual ~CachedCase() { fs::remove_all(dir); }
};

template <int dim>
struct DamBreak final : CachedCase {
    std::unique_ptr<SphSolver<dim>> solver;  // destroyed before the base removes its directory
};

std::unique_ptr<CachedCase> cached;

void writeFile(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "FoamFile { version 2.0; format ascii; class dictionary; }\n" << text;
}

template <int dim>
std::string blockParticlesDict(int k) {
    std::ostringstream d;
    d.precision(17);
    if (dim == 2) {
        const double a = 0.05715;
        d << "dimension 2;\ndx " << a / k << ";\n"
          << "fluid { column { type box; min (0 0); max (" << a << " " << 2 * a << "); U (" << std::sqrt(2 * 9.81 * 2 * a) << " 0); } }\n"
          << "walls { tank { type box; min (0 0); max (" << 8 * a << " " << 4 * a
          << "); layers 2; layout lattice; open (yMax); } }\n";
    } else {
        d << "dimension 3;\ndx " << 0.6 / k << ";\n"
          << "fluid { water { type box; min (0 0 0); max (0.6 0.6 0.6); U (" << std::sqrt(2 * 9.81 * 0.6) << " 0 0); } }\n"
          << "walls { tank { type box; min (0 0 0); max (1.6 0.6 1.0); layers 2; open (zMax); } }\n";
    }
    return d.str();
}

//- The solver of `method`'s dam break at resolution k, started (set up on first use).
template <int dim>
SphSolver<dim>& damBreak(const std::string& method, int k) {
    const std::string key = method + "/" + std::to_string(dim) + "D/" + std::to_string(k);
    if (cached && cached->key == key) return *static_cast<DamBreak<dim>&>(*cached).solver;
    cached.reset();
    auto c = std::make_unique<DamBreak<dim>>();
    c->key = key;
    c->dir = fs::temp_directory_path() / ("msphBenchStep-" + std::to_string(::getpid()));
    fs::remove_all(c->dir);
    const std::size_t slash = method.find('/');  // <method>[/<timeScheme>]
    const fs::path tutorial = fs::path(MSPH_SOURCE_DIR) / "tutorials/damBreak2D" / method.substr(0, slash);
    fs::create_directories(c->dir / "system");
    fs::create_directories(c->dir / "constant");
    fs::copy_file(tutorial / "system/msphSchemes", c->dir / "system/msphSchemes");
    if (slash != std::string::npos)  // a later entry overrides the tutorial's
        std::ofstream(c->dir / "system/msphSchemes", std::ios::app) << "\ntimeScheme " << method.substr(slash + 1) << ";\n";
    fs::copy_file(tutorial / "constant/turbulenceProperties", c->dir / "constant/turbulenceProperties");
    writeFile(c->dir / "system/controlDict",
              "libs (msphKernels msphCorrections msphBoundaries msphSampling);\nstartFrom startTime;\nstartTime 0;\n"
              "stopAt endTime;\nendTime 1e6;\nwriteControl adjustableRunTime;\nwriteInterval 1e6;\n"
              "writeFormat binary;\nlogInterval 1000000000;\n");
    writeFile(c->dir / "system/blockParticlesDict", blockParticlesDict<dim>(k));
    writeFile(c->dir / "constant/physicalProperties",
              dim == 2 ? "rho0 1000;\ng (0 -9.81);\nequationOfState { type tait; c0 24; }\n"
                       : "rho0 1000;\ng (0 0 -9.81);\nequationOfState { type tait; c0 30; }\n");
    const std::string cmd = std::string(MSPH_BIN_DIR) + "/blockParticles -case " + c->dir.string() + " > " +
                            (c->dir / "log.blockParticles").string();
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("blockParticles failed: see " + (c->dir / "log.blockParticles").string());
    const Dictionary controlDict = Dictionary::read((c->dir / "system/controlDict").string());
    loadLibraries(controlDict);
    c->solver = std::make_unique<SphSolver<dim>>(c->dir.string(), controlDict);
    c->solver->start();
    SphSolver<dim>& solver = *c->solver;
    cached = std::move(c);
    return solver;
}

template <int dim>
void step(benchmark::State& state, const std::string& method) {
    SphSolver<dim>* solver = nullptr;
    try {
        solver = &damBreak<dim>(method, static_cast<int>(state.range(0)));
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    const long builds = solver->neighbourBuilds();
    for (auto _ : state)
        if (!solver->advance()) {
            state.SkipWithError("the run stopped");
            return;
        }
    const double n = static_cast<double>(solver->particles().size());
    state.counters["particles"] = n;
    state.counters["particle-steps/s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["builds/step"] = static_cast<double>(solver->neighbourBuilds() - builds) / static_cast<double>(state.iterations());
    state.counters["t"] = solver->time();
}

//- Steps per repetition: about 1e6 particle-steps, from the particle count of resolution k, and at
//  least 5, so that every repetition holds a build of the neighbour list (every 2-5 steps here).
long iterations(int dim, int k) {
    const double n = dim == 2 ? 2.0 * k * k + 32.0 * k : std::pow(k, 3) + 32.0 * k * k;
    return std::max(5L, std::lround(1e6 / n));
}

}  // namespace

void step2D(benchmark::State& state, const char* method) { step<2>(state, method); }
void step3D(benchmark::State& state, const char* method) { step<3>(state, method); }

//- Registers step<dim>D/<method>/<k> for each resolution k (the benchmark adds /<k>).
void registerSteps(int dim, const char* method, std::initializer_list<int> ks) {  // method: a literal, kept by the benchmark
    for (const int k : ks)
        benchmark::RegisterBenchmark(("step" + std::to_string(dim) + "D/" + std::string(method)).c_str(),
                                     dim == 2 ? step2D : step3D, method)
            ->Arg(k)
            ->Iterations(iterations(dim, k))
            ->UseRealTime()
            ->Repetitions(5)
            ->ReportAggregatesOnly(true)
            ->Unit(benchmark::kMillisecond);
}

int main(int argc, char** argv) {
    // k: 2D 64 / 220 / 700 (1.0e4 / 1.0e5 / 1.0e6 particles), 3D 15 / 38 / 90 (1.1e4 / 1.0e5 / 9.9e5).
    for (const char* method : {"SPH", "SPH-T", "mSPH-T", "mSPH-T-K"}) {
        registerSteps(2, method, {64, 220, 700});
        registerSteps(3, method, {15, 38, 90});
    }
    for (const char* method : {"SPH/velocityVerlet", "SPH-T/velocityVerlet", "mSPH-T/velocityVerlet", "mSPH-T-K/velocityVerlet"}) {
        registerSteps(2, method, {220});
        registerSteps(3, method, {38});
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    cached.reset();
    benchmark::Shutdown();
    return 0;
}
