// The hot path, piece by piece, on a perturbed still-water block with walls
// (cubic spline, h = 1.25 dx, 2 wall layers, 2D and 3D, about 1e4, 1e5 and
// 1e6 fluid particles):
//   pass:       one right-hand side (the gather pass where the method needs
//               one, then the fused pass). A predictor-corrector or
//               velocity-Verlet step is two right-hand sides. Counters: time
//               per accepted pair (r < 2h; what a pass evaluates), pairs per
//               particle, bytes per particle with their breakdown.
//   gather:     the same pass with each particle gathering over all its
//               neighbours (every pair evaluated twice), against which the
//               default (each pair once) was chosen.
//   neighbours: one sorted build of the neighbour list (cells, reorder, list).
//   shifting:   one particle-shifting pass (after every step where it is on).
// Real time, median of 5 repetitions.
#include "core/Libraries.hpp"
#include "particles/ParticleGenerators.hpp"
#include "interaction/InteractionPass.hpp"
#include "particles/SphModels.hpp"

#include <benchmark/benchmark.h>

#include <random>

using namespace msph;

namespace {

template <int dim>
struct Block {
    SphSettings<dim> s;
    ParticleSet<dim> P;
    NeighbourList<dim> neighbours;
    std::vector<double> p, c, drho;
    std::vector<Vector<dim>> dudt, U;

    explicit Block(int n) {  // n fluid particles along each axis
        const double dx = 0.01;
        s.dx = dx;
        s.h = 1.25 * dx;
        s.eta2 = 0.01 * s.h * s.h;
        s.eos = TaitEquation(1000, 20);
        s.g[dim - 1] = -9.81;
        s.kernel = "cubicSpline";
        s.minReciprocalCondition = 1e-3;
        const Vector<dim> lo = Vector<dim>::Zero(), hi = Vector<dim>::Constant(n * dx);
        std::mt19937 gen(1);
        std::uniform_real_distribution<double> jitter(-0.05 * dx, 0.05 * dx);
        for (auto x : fillBox<dim>(lo, hi, dx)) {
            for (int d = 0; d < dim; ++d) x[d] += jitter(gen);
            P.add(x, Vector<dim>::Constant(jitter(gen) * 10), 1000 + jitter(gen) * 100, 1000 * std::pow(dx, dim), fluid);
        }
        std::array<bool, 2 * dim> open{};
        open[2 * dim - 1] = true;
        for (const auto& x : wallBox<dim>(lo, hi, dx, 2, WallLayout::lattice, open))
            P.add(x, Vector<dim>::Zero(), 1000, 1000 * std::pow(dx, dim), boundary);
        neighbours.setSkin(0.2 * s.h);
        neighbours.buildSorted(P, 2 * s.h);
        const std::size_t N = P.size();
        p.resize(N);
        c.resize(N);
        for (std::size_t a = 0; a < N; ++a) {
            p[a] = s.eos.pressure(P.rho[a]);
            c[a] = s.eos.soundSpeed(P.rho[a]);
        }
        drho.resize(N);
        dudt.resize(N);
        U.resize(N);
    }

    //- Pairs a pass evaluates: listed and within the support.
    double acceptedPairs() const {
        double pairs = 0;
        for (std::size_t a = 0; a < P.size(); ++a)
            neighbours.forEach(a, [&](std::size_t b) { pairs += (P.x[a] - P.x[b]).squaredNorm() < 4 * s.h * s.h; });
        return pairs;
    }
};

template <int dim>
void pass(benchmark::State& state, const std::string& model, const std::string& correction, bool once = true) {
    Block<dim> block(static_cast<int>(state.range(0)));
    block.s.eachPairOnce = once;
    if (correction == "completeness") block.s.momentum = SphSettings<dim>::Momentum::stabilised;  // the tutorial's
    const auto* factory = InteractionPass<dim>::table().find("cubicSpline/" + model + "/" + correction);
    if (!factory) {
        state.SkipWithError("no such pass in msphInteraction");
        return;
    }
    const auto rhs = (*factory)(block.s, Dictionary::parse("model " + model + ";", "bench"));
    PassOutput<dim> out{block.drho, block.dudt, block.U, {}, 0};
    const PassInput<dim> in{block.P, block.p, block.c, block.neighbours};
    for (auto _ : state) {
        rhs->compute(in, out);
        benchmark::DoNotOptimize(block.drho.data());
    }
    const double n = static_cast<double>(block.P.size()), pairs = block.acceptedPairs();
    state.SetItemsProcessed(state.iterations() * static_cast<long>(n));
    state.counters["particles"] = n;
    state.counters["pairs/particle"] = pairs / n;
    state.counters["per_pair"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);  // seconds
    // per particle: x, u, rho, m, type, id; p and c; the rates drho/dt, du/dt, U; the step's copy of x, u,
    // rho (the solver's, restored when a step fails). A velocity-Verlet step carries one more set of rates.
    const double V = sizeof(Vector<dim>), D = sizeof(double);
    const double stateBytes = (2 * V + 2 * D + sizeof(std::uint8_t) + sizeof(std::int64_t)) + 2 * D + (D + 2 * V) + (2 * V + D);
    state.counters["B/particle"] = stateBytes + block.neighbours.bytesPerParticle() + rhs->bytesPerParticle();
    state.counters["B_list"] = block.neighbours.bytesPerParticle();
    state.counters["B_pass"] = static_cast<double>(rhs->bytesPerParticle());
}

template <int dim>
void neighbours(benchmark::State& state) {
    Block<dim> block(static_cast<int>(state.range(0)));
    for (auto _ : state) block.neighbours.buildSorted(block.P, 2 * block.s.h);
    state.SetItemsProcessed(state.iterations() * static_cast<long>(block.P.size()));
    state.counters["particles"] = static_cast<double>(block.P.size());
}

//- One particle-shifting pass (particleShifting { type fickian; }), the positions restored between passes.
template <int dim>
void shifting(benchmark::State& state) {
    Block<dim> block(static_cast<int>(state.range(0)));
    std::string error;
    if (!loadLibrary("msphCorrections", error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    const auto shift = ParticleShifting<dim>::New(block.s, Dictionary::parse("particleShifting { type fickian; }", "bench"));
    const auto x = block.P.x;
    for (auto _ : state) {
        shift->apply(block.P, block.neighbours, 1e-4);
        state.PauseTiming();
        block.P.x = x;
        state.ResumeTiming();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long>(block.P.size()));
    state.counters["particles"] = static_cast<double>(block.P.size());
}

}  // namespace

void pass2D(benchmark::State& state, const char* model, const char* correction) { pass<2>(state, model, correction); }
void pass3D(benchmark::State& state, const char* model, const char* correction) { pass<3>(state, model, correction); }
//- The same passes with every particle gathering over all its neighbours (eachPairOnce false): twice the pair work.
void gather2D(benchmark::State& state, const char* model, const char* correction) { pass<2>(state, model, correction, false); }
void gather3D(benchmark::State& state, const char* model, const char* correction) { pass<3>(state, model, correction, false); }

// SPH: artificial viscosity; SPH-T: laminar + SPS; mSPH-T-K: laminar + SPS with the
// completeness correction (the gather pass and the fused pass), stabilised form (the tutorials' own).
#define MSPH_BENCH(name, ...) \
    BENCHMARK_CAPTURE(name, __VA_ARGS__)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond)
MSPH_BENCH(pass2D, SPH, "artificial", "none")->Arg(100)->Arg(316)->Arg(1000);
MSPH_BENCH(pass2D, SPH_T, "laminarSPS", "none")->Arg(100)->Arg(316)->Arg(1000);
MSPH_BENCH(pass2D, mSPH_T_K, "laminarSPS", "completeness")->Arg(100)->Arg(316)->Arg(1000);
MSPH_BENCH(pass3D, SPH, "artificial", "none")->Arg(22)->Arg(46)->Arg(100);
MSPH_BENCH(pass3D, SPH_T, "laminarSPS", "none")->Arg(22)->Arg(46);
MSPH_BENCH(pass3D, mSPH_T_K, "laminarSPS", "completeness")->Arg(22)->Arg(46)->Arg(100);
MSPH_BENCH(gather2D, SPH, "artificial", "none")->Arg(316);
MSPH_BENCH(gather2D, mSPH_T_K, "laminarSPS", "completeness")->Arg(316);
MSPH_BENCH(gather3D, SPH, "artificial", "none")->Arg(46);
MSPH_BENCH(gather3D, mSPH_T_K, "laminarSPS", "completeness")->Arg(46);
BENCHMARK_TEMPLATE(neighbours, 2)->Arg(100)->Arg(316)->Arg(1000)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(neighbours, 3)->Arg(22)->Arg(46)->Arg(100)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(shifting, 2)->Arg(316)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(shifting, 3)->Arg(46)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
