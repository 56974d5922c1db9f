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
// Counters: particles (fluid and boundary), particle-steps per second (and per fluid particle),
// neighbour-list builds per step, the simulated time reached.
// Real time, median of 5 repetitions; threads from OMP_NUM_THREADS.
#include "SphSolver.hpp"

#include "core/Dictionary.hpp"
#include "core/Libraries.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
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
    virtual ~CachedCase() {
        std::error_code ec;  // a pair of cases (below) has no directory of its own
        fs::remove_all(dir, ec);
    }
};

template <int dim>
struct DamBreak final : CachedCase {
    std::unique_ptr<SphSolver<dim>> solver;  // destroyed before the base removes its directory
};

template <int dim>
struct CasePair final : CachedCase {
    std::unique_ptr<DamBreak<dim>> method, reference;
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

template <int dim>
std::string caseKey(const std::string& method, int k) {
    return method + "/" + std::to_string(dim) + "D/" + std::to_string(k);
}

//- `method`'s dam break at resolution k in its own directory (`tag` tells two apart), started.
template <int dim>
std::unique_ptr<DamBreak<dim>> setUp(const std::string& method, int k, const std::string& tag) {
    auto c = std::make_unique<DamBreak<dim>>();
    c->key = caseKey<dim>(method, k);
    c->dir = fs::temp_directory_path() / ("msphBenchStep-" + std::to_string(::getpid()) + tag);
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
    return c;
}

//- The solver of `method`'s dam break at resolution k, started (set up on first use).
template <int dim>
SphSolver<dim>& damBreak(const std::string& method, int k) {
    const std::string key = caseKey<dim>(method, k);
    if (cached && cached->key == key) return *static_cast<DamBreak<dim>&>(*cached).solver;
    cached.reset();
    auto c = setUp<dim>(method, k, "");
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
    const auto& P = solver->particles();
    const double n = static_cast<double>(P.size());
    const double fluid = static_cast<double>(std::count(P.type.begin(), P.type.end(), msph::fluid));
    state.counters["particles"] = n;
    state.counters["particle-steps/s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
    // the walls' share falls as a 3D case grows (its surface against its volume), and a wall particle
    // costs a fraction of a fluid one: per fluid particle the sizes compare the code, not the geometry
    state.counters["fluid-particle-steps/s"] = benchmark::Counter(fluid, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["builds/step"] = static_cast<double>(solver->neighbourBuilds() - builds) / static_cast<double>(state.iterations());
    state.counters["t"] = solver->time();
}

//- One step of `method`, then one of standard SPH with the same time scheme, in turn, each timed:
//  the time per step against SPH's as the counter `ratio` (the benchmark's own time is `method`'s).
//  Taken in turn, the two see the same machine: this one's speed drifts by up to 1.5x from minute to
//  minute, so that separate runs of the two compare two machines.
template <int dim>
void versusSph(benchmark::State& state, const std::string& method) {
    const int k = static_cast<int>(state.range(0));
    const std::size_t slash = method.find('/');
    const std::string reference = "SPH" + (slash == std::string::npos ? std::string() : method.substr(slash));
    const std::string key = "versus " + caseKey<dim>(method, k);
    if (!cached || cached->key != key) {
        cached.reset();
        auto c = std::make_unique<CasePair<dim>>();
        c->key = key;
        try {
            c->method = setUp<dim>(method, k, "-method");
            c->reference = setUp<dim>(reference, k, "-reference");
        } catch (const std::exception& e) {
            state.SkipWithError(e.what());
            return;
        }
        cached = std::move(c);
    }
    auto& pair = static_cast<CasePair<dim>&>(*cached);
    SphSolver<dim>& m = *pair.method->solver;
    SphSolver<dim>& s = *pair.reference->solver;
    using Clock = std::chrono::steady_clock;
    double tMethod = 0, tReference = 0;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        const bool ranMethod = m.advance();
        const auto t1 = Clock::now();
        const bool ranReference = s.advance();
        const auto t2 = Clock::now();
        if (!ranMethod || !ranReference) {
            state.SkipWithError("a run stopped");
            return;
        }
        const double dtMethod = std::chrono::duration<double>(t1 - t0).count();
        tMethod += dtMethod;
        tReference += std::chrono::duration<double>(t2 - t1).count();
        state.SetIterationTime(dtMethod);
    }
    state.counters["particles"] = static_cast<double>(m.particles().size());
    state.counters["ratio"] = tMethod / tReference;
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
void versusSph2D(benchmark::State& state, const char* method) { versusSph<2>(state, method); }
void versusSph3D(benchmark::State& state, const char* method) { versusSph<3>(state, method); }

//- Registers <kind><dim>D/<method>/<k> for each resolution k (the benchmark adds /<k>): `step`
//  timed in real time, `versusSPH` by the step's own timer (manual time).
void registerSteps(const std::string& kind, int dim, const char* method, std::initializer_list<int> ks) {  // method: a literal, kept by the benchmark
    const bool versus = kind == "versusSPH";
    const auto run = versus ? (dim == 2 ? versusSph2D : versusSph3D) : (dim == 2 ? step2D : step3D);
    for (const int k : ks) {
        auto* b = benchmark::RegisterBenchmark((kind + std::to_string(dim) + "D/" + std::string(method)).c_str(), run, method)
                      ->Arg(k)
                      ->Iterations(iterations(dim, k))
                      ->Repetitions(5)
                      ->ReportAggregatesOnly(true)
                      ->Unit(benchmark::kMillisecond);
        if (versus) b->UseManualTime();
        else b->UseRealTime();
    }
}

int main(int argc, char** argv) {
    // k: 2D 64 / 220 / 700 (1.0e4 / 1.0e5 / 1.0e6 particles), 3D 15 / 38 / 90 (1.1e4 / 1.0e5 / 9.9e5).
    for (const char* method : {"SPH", "SPH-T", "mSPH-T", "mSPH-T-K"}) {
        registerSteps("step", 2, method, {64, 220, 700});
        registerSteps("step", 3, method, {15, 38, 90});
    }
    for (const char* method : {"SPH/velocityVerlet", "SPH-T/velocityVerlet", "mSPH-T/velocityVerlet", "mSPH-T-K/velocityVerlet"}) {
        registerSteps("step", 2, method, {220});
        registerSteps("step", 3, method, {38});
    }
    for (const char* method : {"mSPH-T-K", "mSPH-T-K/velocityVerlet"}) {
        registerSteps("versusSPH", 2, method, {220});
        registerSteps("versusSPH", 3, method, {38});
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    cached.reset();
    benchmark::Shutdown();
    return 0;
}
